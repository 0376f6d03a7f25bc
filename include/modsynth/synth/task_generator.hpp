#pragma once
// Feasible tasks by construction (Campos et al. Sec. IV-B): a random design and random
// joint angles give the target points by forward kinematics. Designs whose
// configurations break the task's own rows (self-collision, obstacle clearance,
// torque) are drawn again, so the generating design is always a solution.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::synth {

struct GeneratorOptions {
  int dof = 3;
  int points = 5;
  int spheres = 0;             ///< obstacles placed close to the generating arm
  double sphere_radius = 0.2;  ///< m
  double clearance = 0.02;
  double max_link = 1.0;       ///< link lengths in [0.1, max_link]
  bool tip_axes = false;       ///< each target also asks for the arm's tip axis there
  /// hebi-x: the task searches 1..dof joints over an alphabet (kHebiAlphabet) instead
  /// of fixing the modules, and the generating arm is one of that search's candidates.
  bool alphabet = false;
  bool brackets = false;  ///< with `alphabet`: HEBI's two light brackets are in it too
  /// With `alphabet`: the base on kHebiBaseGrid, the generating arm at one of its placements.
  bool base_grid = false;
  double time_limit = 30.0;
  std::uint64_t seed = 1;
};

struct GeneratedTask {
  std::string yaml;             ///< a complete task file
  Eigen::VectorXd design;       ///< the generating design (dh chain layout)
  std::vector<Eigen::VectorXd> q;
};

/// Throws std::runtime_error if no valid arm is found in a bounded number of draws.
GeneratedTask generateDhTask(const GeneratorOptions& options, const std::string& name);

/// The same for a random hebi-x arm of `dof` actuators (X8 at the base, X5 further
/// out), each followed by a link of any kind with random extension in [0.05, max_link]
/// and twist, or a bracket, then an end effector; the base at the origin on a ground plane, torque limits on.
/// The task fixes the module sequence; the synthesis finds extensions, twists and angles.
/// With `alphabet`, the arm is a random candidate of the search over kHebiAlphabet with
/// `dof` joints, and the task asks for that search from one joint up; with `base_grid`
/// the candidate is drawn with its base placement, and the task has the grid.
GeneratedTask generateHebiTask(const GeneratorOptions& options, const std::string& name);

/// The modules an alphabet task may use: three actuators, the link and the end effector
/// (and with `brackets` the two light brackets).
inline const char* const kHebiAlphabet = "[X8-9, X5-9, X5-4, link, end-effector]";
inline const char* const kHebiAlphabetWithBrackets =
    "[X8-9, X5-9, X5-4, link, X5LightLeft, X5LightRight, end-effector]";
/// The base grid of `base_grid` tasks: 2 x 2 points 0.4 m apart, turned 0 or 90 degrees.
inline const char* const kHebiBaseGrid = "base:\n  grid: {x: [-0.2, 0.2], y: [-0.2, 0.2], yaw_deg: [0, 90]}\n";

}  // namespace modsynth::synth
