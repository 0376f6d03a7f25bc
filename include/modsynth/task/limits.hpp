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
  static constexpr int motion_rows = 1000000;  ///< rows of one design's motion
};

/// What one catalog may hold (docs/TASK_FORMAT.md, "Catalog limits"): every figure
/// finite and within a range no real module leaves, so no product of them overflows.
struct CatalogLimits {
  static constexpr int modules = 1000;
  static constexpr double mass = 1e4;            ///< kg; also kg/m for mass_per_length
  static constexpr double torque = 1e5;          ///< N m
  static constexpr double min_speed = 0.01;      ///< rad/s
  static constexpr double max_speed = 1e3;       ///< rad/s
  static constexpr double min_acceleration = 0.01;  ///< rad/s^2
  static constexpr double max_acceleration = 1e5;   ///< rad/s^2
  static constexpr double inertia = 1e6;         ///< kg m^2, each entry
  static constexpr double angle_deg = 3600.0;    ///< rpy_deg, each component
  static constexpr double twist = 62.83185307179586;  ///< rad (3600 degrees)
};

}  // namespace modsynth::task
