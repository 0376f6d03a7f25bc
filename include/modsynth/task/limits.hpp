#pragma once
// What one task may ask for (docs/TASK_FORMAT.md, "Size limits"): beyond these a file
// is refused when it is read, with the one-line error, so no later stage runs out of
// memory, overflows or runs for hours on a typo.
namespace modsynth::task {

struct Limits {
  static constexpr int targets = 5000;
  static constexpr int waypoints_per_target = 200;
  static constexpr int waypoints = 20000;   ///< (targets - 1) * (waypoints_per_target + 1) + 1
  static constexpr int obstacles = 1000;
  static constexpr int seeds = 100000;
  static constexpr int threads = 256;
  static constexpr int keep = 16;  ///< solver.keep: designs written
  static constexpr int planner_iterations = 100000000;
  static constexpr double coordinate = 1e4;  ///< m: any position, size or radius
  static constexpr double link_length = 100.0;  ///< m
  static constexpr double clearance = 10.0;  ///< m
  static constexpr double payload = 1e4;     ///< kg
  static constexpr double carried_mass = 1e4;  ///< kg: max_carried_mass
  static constexpr double gravity = 1e3;     ///< m/s^2, each component
};

}  // namespace modsynth::task
