#pragma once
// A serial chain as a list of elementary motions (DESIGN.md, "the one idea"):
//   fixed  - a constant transform,
//   joint  - a rotation about local z by theta (one value per waypoint),
//   design - a translation along, or rotation about, a local axis by a design variable.
// Frame f is the pose after motions [0, f): frame 0 is the world, the last frame is the
// tool. A Chain is immutable once built; kinematics/chain_workspace.hpp holds the
// per-thread mutable state.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"

namespace modsynth::model {

enum class MotionType { Fixed, Joint, DesignRotation, DesignTranslation };

struct Motion {
  MotionType type = MotionType::Fixed;
  int axis = 2;       ///< local axis 0 = x, 1 = y, 2 = z (joint and design motions)
  int variable = -1;  ///< joint index (Joint) or design index (Design*)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Fixed only
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< Fixed only
  bool rotates = false;  ///< Fixed only: rotation is not the identity
  int module = -1;    ///< index of the module in the sequence that made it (-1: base)
};

/// A rigid body rigidly attached to one frame. Its mass may be affine in one design
/// variable (a link whose mass grows with its extension).
struct Body {
  int frame = 0;
  double mass = 0.0;
  int mass_variable = -1;  ///< design index, or -1 for a constant mass
  double mass_slope = 0.0; ///< kg per unit of that design variable
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< centre of mass in the frame
  /// Inertia about the centre of mass, in the frame's axes (zero: a point mass).
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  int module = -1;
  bool is_payload = false;  ///< the task's payload at the tool, not a module's mass
  int shape = -1;  ///< a cylinder of `shapes` this mass fills (a link's tube), or -1
};

/// What a drawn solid is a part of, for its colour.
enum class ShapeRole { Housing, Tube, LinkEnd, Bracket, Tool };

/// A solid of a module, for the URDF's visual geometry, the tube inertias and pictures:
/// a box of edges `size` centred at `center` in frame `frame` (axes of that frame), or
/// a cylinder of `radius` from the origin of frame `frame` to that of frame `to` (a
/// tube, whose length follows the design).
struct Shape {
  enum class Kind { Box, Cylinder };
  Kind kind = Kind::Box;
  ShapeRole role = ShapeRole::Housing;
  int frame = 0;
  int to = -1;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  int module = -1;
};

struct DesignVariable {
  std::string name;  ///< e.g. "base.x", "link_1.length", "link_1.twist"
  double lower = 0.0;
  double upper = 0.0;
  bool is_length = false;  ///< counted by the length objective
};

struct JointInfo {
  std::string name;             ///< joint_1, joint_2, ...
  int module = -1;
  std::string module_name;
  double continuous_torque = 0.0;  ///< 0: no torque limit (dh catalog)
  double peak_torque = 0.0;
  double max_speed = 0.0;          ///< rad/s (0: unknown)
  double max_acceleration = 0.0;   ///< rad/s^2 (0: unknown)
  double rotor_inertia = 0.0;      ///< kg m^2 at the joint (ModuleSpec::rotor_inertia)
  /// rad: the end stops the URDF writes, +-2 pi without any (model/joint_range.hpp).
  double lower = -2.0 * M_PI, upper = 2.0 * M_PI;
  Range limits() const { return {lower, upper}; }
};

/// A module that may carry at most `max_mass` kg (model/carried_mass.hpp).
struct CarriedLimit {
  int module = 0;  ///< index into Chain::modules
  double max_mass = 0.0;
};

/// A segment of the centre line, between the origins of two frames.
struct Segment {
  int from = 0;
  int to = 0;
  int module = -1;
  /// m: a module set's capsule radius (BodyCapsule); 0 for other catalogs, whose
  /// clearance is the radius.
  double radius = 0.0;
};

struct Chain {
  std::vector<Motion> motions;
  std::vector<Body> bodies;
  std::vector<DesignVariable> design;
  std::vector<JointInfo> joints;
  std::vector<Segment> segments;  ///< the centre line, base to tool, in order
  std::vector<Shape> shapes;      ///< the solids of the modules, in chain order
  std::vector<std::string> modules;  ///< the module sequence it was built from
  std::vector<CarriedLimit> carried_limits;  ///< modules with a load limit, in chain order
  /// The segments are a module set's body capsules (each rigid with one body), not a
  /// centre line: two are checked against each other when two joints or more lie
  /// between them (Timor's rule), and they need not join up.
  bool body_capsules = false;

  // Derived by the builder, so inner loops skip fixed motions without testing them.
  std::vector<int> joint_motions;     ///< motion index of joint j
  std::vector<int> variable_motions;  ///< indices of all joint and design motions, in order
  std::vector<int> variable_bodies;   ///< bodies whose mass depends on a design variable
  // Slot s is variable motion variable_motions[s]; the statics sum bodies per slot.
  std::vector<int> joints_upstream;   ///< per slot: joints whose motion comes before it
  std::vector<int> body_slot;         ///< per body: last slot before its frame, -1: none
  std::vector<int> body_joints;       ///< per body: joints whose motion comes before its frame
  std::vector<int> joint_slot;        ///< slot of joint j

  int numFrames() const { return static_cast<int>(motions.size()) + 1; }
  int toolFrame() const { return static_cast<int>(motions.size()); }
  int numJoints() const { return static_cast<int>(joints.size()); }
  int numDesign() const { return static_cast<int>(design.size()); }
  /// Index of the motion of joint j.
  int jointMotion(int j) const { return joint_motions.at(j); }
  /// Fills the derived index lists above; the builder calls it last.
  void index();
  /// Whether no joint moves segment s relative to the world: it comes before the first
  /// joint (the base), or lies on the first joint's axis (after that joint only
  /// translations along its z: it turns in place). Such a part may rest on the surface
  /// the arm is mounted on.
  bool fixedToMount(int s) const;
  /// m: the radius of segment s's capsule: the task's clearance, or a module set's
  /// capsule where that is larger.
  double capsuleRadius(int s, double clearance) const { return std::max(clearance, segments.at(s).radius); }
  /// kg: the task's payload the chain carries at its tool (0 without one).
  double payloadMass() const;
  /// Lower and upper bounds of the design vector, and its midpoint.
  Eigen::VectorXd designLower() const;
  Eigen::VectorXd designUpper() const;
};

}  // namespace modsynth::model
