#pragma once
// A module catalog: what each module of a kit is, in numbers. Plain data; the YAML
// reader lives in the task area (task/catalog_reader.hpp).
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::model {

/// Limits for a joint whose catalog gives none: speed (rad/s) and acceleration (rad/s^2).
constexpr double kDefaultMaxSpeed = 1.0;
constexpr double kDefaultMaxAcceleration = 2.0;

/// A closed interval [min, max].
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool contains(double v) const { return v >= min && v <= max; }
};

enum class ModuleType {
  DhModule,     ///< Campos et al.: joint, fixed offset along z, link along x, twist about x
  Actuator,     ///< a rotary actuator: housing, output offset along z, then the joint
  Link,         ///< a link with variable extension (along x) and twist (about x), HRDF meaning
  Bracket,      ///< a fixed transform with mass
  EndEffector,  ///< the tool: a fixed transform with mass; its frame is the tool frame
  Composed,     ///< a module of a Timor module set: bodies and joints of fixed geometry (`steps`)
};

const char* to_string(ModuleType type);

/// How a link's tube meets a module (HRDF `input`/`output`): across the module's axis
/// (right-angle) or along it (inline).
enum class LinkInterface { RightAngle, Inline };

/// A joint of a composed module: it turns about its frame's z (Timor's revolute joint).
struct ComposedJoint {
  Range position_limits{-2.0 * M_PI, 2.0 * M_PI};  ///< rad
  double peak_torque = 0.0;       ///< N m; the limit on the whole joint torque
  double max_speed = 0.0;         ///< rad/s
  double max_acceleration = 0.0;  ///< rad/s^2 (0: none given)
  double rotor_inertia = 0.0;     ///< kg m^2: gear ratio squared times motor inertia
  double friction_coulomb = 0.0;  ///< N m
  double friction_viscous = 0.0;  ///< N m s/rad
  /// N m left for inertia and gravity: the peak torque less the most friction can take
  /// within the speed limit (Timor adds friction to the inverse dynamics).
  double torqueBudget() const;
};

/// A capsule (the points within `radius` of the segment a-b) that holds part of a body's
/// collision geometry, in the body's frame.
struct BodyCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// One step through a composed module, from its input connector to its output one.
struct ComposedStep {
  enum class Kind { Fixed, Joint, Body };
  Kind kind = Kind::Fixed;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Fixed
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< Fixed
  ComposedJoint joint;                                     ///< Joint
  // Body: its mass, centre of mass and inertia about it in the body frame, capsules
  // that hold its collision geometry, and the box (in the body's axes) that bounds it,
  // for pictures.
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  std::vector<BodyCapsule> capsules;
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero(), box_size = Eigen::Vector3d::Zero();
};

/// A connector of a composed module. Two mate when their types and sizes are equal and
/// their genders are m and f, or both h.
struct ModuleConnector {
  std::string id, type, gender;
  std::vector<double> size;
};

/// One module of a catalog. Which fields matter depends on `type` (see data/catalogs/).
struct ModuleSpec {
  std::string name;
  ModuleType type = ModuleType::Bracket;
  std::string hrdf;  ///< HEBI's HRDF type name (empty: not an HRDF element)
  /// What the input and output mount to, as HRDF interface types ("X-AO-B"): see
  /// model/module_interfaces.hpp. Empty: fits anything.
  std::string interface_in, interface_out;

  // DhModule: actuator offset d along the joint axis. Actuator: output offset along z.
  double offset = 0.0;

  // Actuator (the limits also DhModule, as nominal figures).
  double mass = 0.0;               ///< kg (also Bracket, EndEffector)
  double continuous_torque = 0.0;  ///< N m; the static-torque limit and the URDF effort
  double peak_torque = 0.0;        ///< N m
  double max_speed = 0.0;          ///< rad/s; the URDF velocity limit
  double max_acceleration = 0.0;   ///< rad/s^2; for the trajectory's timing
  /// kg m^2: the motor's rotor inertia as the joint feels it (times the gear ratio
  /// squared); it adds rotor_inertia * ddq to the joint's torque. Actuator.
  double rotor_inertia = 0.0;
  /// rad: the joint's end stops (also DhModule); +-2 pi (model/joint_range.hpp) for none.
  Range position_limits{-2.0 * M_PI, 2.0 * M_PI};
  /// kg the module may carry: every module after it and the payload (Romiti et al.'s
  /// load capacity; Actuator, Link, Bracket, EndEffector). Infinity: no limit.
  double max_carried_mass = INFINITY;

  /// Centre of mass in the module's input frame, and the inertia about it
  /// (ixx, iyy, izz, ixy, ixz, iyz; kg m^2): Actuator, Bracket, EndEffector.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> inertia = Eigen::Matrix<double, 6, 1>::Zero();

  // Link: mass = mass_base + mass_per_length * (extension + mass_length_offset).
  double mass_base = 0.0;
  double mass_per_length = 0.0;
  double mass_length_offset = 0.0;
  double edge_to_center = 0.0;  ///< height of the tube above a right-angle face (m)
  double tube_radius = 0.0;     ///< the tube's radius (m), drawn and for its inertia; DhModule too
  LinkInterface input = LinkInterface::RightAngle, output = LinkInterface::RightAngle;
  Range twist{0.0, 0.0};        ///< bounds on the twist (rad); DhModule too

  // Bracket, EndEffector: the transform from input to output (RPY in radians).
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();

  /// The solid drawn for an actuator's housing, a bracket, an end effector or a dh
  /// module's joint: a box of edges box_size centred at box_center in the input frame
  /// (zero size: none).
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();

  // Composed: the steps from the input connector to the output one, and the connectors.
  std::vector<ComposedStep> steps;
  ModuleConnector connector_in, connector_out;
  int numJoints() const;
};

struct Catalog {
  std::string name;
  std::string description;
  /// A Timor module set (every module Composed): the file it was read from.
  std::string module_set_file;
  /// Modules of a module set modsynth cannot build, one line each (`check` prints them).
  std::vector<std::string> left_out;
  std::vector<ModuleSpec> modules;

  /// The module called `name`, or nullptr.
  const ModuleSpec* find(const std::string& module_name) const;
};

}  // namespace modsynth::model
