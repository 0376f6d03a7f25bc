#include "modsynth/verify/design_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "modsynth/kinematics/newton_euler.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/urdf/urdf_writer.hpp"

namespace modsynth::verify {

DesignChecker::DesignChecker(const task::TaskSpec& task, const scene::Scene& scene, urdf::UrdfModel urdf,
                             const std::vector<std::string>& modules, const std::string& tip_link)
    : task_(task), world_(scene.world()), urdf_(std::move(urdf)) {
  tip_ = urdf_.linkIndex(tip_link);
  if (tip_ < 0) throw std::runtime_error("the URDF has no link '" + tip_link + "'");
  std::vector<double> acceleration, torque, motion_torque, rotor;
  const bool peak = task.planning.torque_limit == task::TorqueLimit::Peak;
  for (const auto& name : modules) {
    const model::ModuleSpec* m = task.catalog.find(name);
    if (m && m->type == model::ModuleType::Composed)
      for (const model::ComposedStep& st : m->steps) {
        if (st.kind != model::ComposedStep::Kind::Joint) continue;
        torque.push_back(st.joint.torqueBudget());
        motion_torque.push_back(st.joint.torqueBudget());
        rotor.push_back(st.joint.rotor_inertia);
        acceleration.push_back(st.joint.max_acceleration > 0.0 ? st.joint.max_acceleration : model::kDefaultMaxAcceleration);
      }
    if (m && (m->type == model::ModuleType::Actuator || m->type == model::ModuleType::DhModule)) {
      torque.push_back(m->continuous_torque);
      motion_torque.push_back(peak && m->peak_torque > 0.0 ? m->peak_torque : m->continuous_torque);
      rotor.push_back(m->rotor_inertia);
      acceleration.push_back(m->max_acceleration > 0.0 ? m->max_acceleration : model::kDefaultMaxAcceleration);
    }
  }
  if (static_cast<int>(torque.size()) != urdf_.numRevolute())
    throw std::runtime_error("the modules name " + std::to_string(torque.size()) + " joints, the URDF has " +
                             std::to_string(urdf_.numRevolute()));
  continuous_torque_ = Eigen::Map<const Eigen::VectorXd>(torque.data(), Eigen::Index(torque.size()));
  motion_torque_ = Eigen::Map<const Eigen::VectorXd>(motion_torque.data(), Eigen::Index(motion_torque.size()));
  rotor_inertia_ = Eigen::Map<const Eigen::VectorXd>(rotor.data(), Eigen::Index(rotor.size()));
  acceleration_ = Eigen::Map<const Eigen::VectorXd>(acceleration.data(), Eigen::Index(acceleration.size()));
  // The payload the file carries must be the task's: the torques are the file's.
  if (const int l = urdf_.linkIndex(urdf::kPayloadLink); l >= 0) {
    urdf_payload_ = true;
    const double mass = urdf_.links[l].mass;
    if (std::abs(mass - task.payload) > 1e-5 * std::max(1.0, task.payload))  // the URDF keeps 6 digits
      throw std::runtime_error("the URDF's payload is " + std::to_string(mass) + " kg, the task's " +
                               std::to_string(task.payload) + " kg");
  }
  speed_.resize(urdf_.numRevolute());
  lower_.resize(urdf_.numRevolute());
  upper_.resize(urdf_.numRevolute());
  for (int j = 0, qi = 0; j < static_cast<int>(urdf_.joints.size()); ++j)
    if (const urdf::UrdfJoint& joint = urdf_.joints[j]; joint.revolute) {
      speed_[qi] = joint.velocity > 0.0 ? joint.velocity : model::kDefaultMaxSpeed;
      // A joint whose file gives no range (lower = upper) is not limited.
      const bool limited = joint.upper > joint.lower;
      lower_[qi] = limited ? joint.lower : -std::numeric_limits<double>::infinity();
      upper_[qi] = limited ? joint.upper : std::numeric_limits<double>::infinity();
      ++qi;
    }
  reach_ = Eigen::VectorXd::Zero(urdf_.numRevolute());
  int qi = 0;
  for (std::size_t j = 0; j < urdf_.joints.size(); ++j) {
    if (!urdf_.joints[j].revolute) continue;
    double offsets = 0.0, extent = 0.0;
    for (std::size_t l = j + 1; l < urdf_.links.size(); ++l) {
      if (l > j + 1) offsets += urdf_.joints[l - 1].origin.translation().norm();
      for (const auto& c : urdf_.links[l].cylinders)
        extent = std::max(extent, offsets + c.origin.translation().norm() + 0.5 * c.length);
      extent = std::max(extent, offsets);
    }
    reach_[qi++] = extent;
  }
  checkLoads(modules);
}

void DesignChecker::checkLoads(const std::vector<std::string>& modules) {
  const int M = static_cast<int>(modules.size());
  auto limitOf = [&](const model::ModuleSpec& m) { return model::maxCarriedMass(m, task_.robot.max_carried_mass); };
  bool any = false;
  for (const auto& name : modules) {
    const model::ModuleSpec* m = task_.catalog.find(name);
    if (!m) throw std::runtime_error("module '" + name + "' is not in catalog '" + task_.catalog.name + "'");
    any = any || std::isfinite(limitOf(*m));
  }
  if (!any) return;
  // The URDF's mass between revolute joints u and u + 1 (u = 0: before the first).
  std::vector<double> part(urdf_.numRevolute() + 1, 0.0);
  for (std::size_t l = 0, u = 0; l < urdf_.links.size(); ++l) {
    if (l > 0 && urdf_.joints[l - 1].revolute) ++u;
    part[u] += urdf_.links[l].mass;
  }
  // Each module's part; a link's mass is unknown (-1) until its part's rest is shared.
  std::vector<int> part_of(M);
  std::vector<double> mass(M);
  for (int i = 0, u = 0; i < M; ++i) {
    const model::ModuleSpec& m = *task_.catalog.find(modules[i]);
    part_of[i] = u;
    mass[i] = m.type == model::ModuleType::Link ? -1.0 : m.mass;
    if (m.type == model::ModuleType::Actuator || m.type == model::ModuleType::DhModule) ++u;  // its output side
  }
  std::vector<double> rest = part;  // what the part's links leave
  for (int i = 0; i < M; ++i)
    if (mass[i] >= 0.0) rest[part_of[i]] -= mass[i];
  for (int i = 0; i < M; ++i) {
    const model::ModuleSpec& m = *task_.catalog.find(modules[i]);
    const double limit = limitOf(m);
    if (!std::isfinite(limit)) continue;
    const int u = part_of[i];
    // The URDF's payload link is in the last part already.
    double carried = urdf_payload_ ? 0.0 : task_.payload;
    for (std::size_t v = u + 1; v < part.size(); ++v) carried += part[v];
    bool link_after = false;
    for (int k = i + 1; k < M && part_of[k] == u; ++k) {
      if (mass[k] >= 0.0) carried += mass[k];
      link_after = link_after || mass[k] < 0.0;
    }
    if (link_after) carried += std::max(0.0, rest[u]);
    loads_.push_back({i, carried, limit});
  }
}

bool loadsHold(const std::vector<LoadCheck>& loads) {
  return std::all_of(loads.begin(), loads.end(), [](const LoadCheck& l) { return l.ok(); });
}

double DesignChecker::clearanceAt(const std::vector<Eigen::Isometry3d>& poses) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < urdf_.links.size(); ++l)
    for (const auto& c : urdf_.links[l].cylinders)
      best = std::min(best, world_.capsuleDistance(poses[l] * c.origin, std::max(task_.clearance, c.radius), c.length));
  return best;
}

PoseCheck DesignChecker::check(const Eigen::VectorXd& q, const task::Target* target) const {
  const auto poses = urdf_.linkPoses(q);
  const Eigen::Isometry3d& tool = poses[tip_];
  PoseCheck out;
  out.tool_position = tool.translation();
  out.tool_axis = tool.linear().col(2);
  if (target) {
    out.position_error = (tool.translation() - target->position).norm();
    if (target->tip_axis) {
      const double c = std::clamp(tool.linear().col(2).dot(*target->tip_axis), -1.0, 1.0);
      out.angle_error_deg = std::acos(c) * 180.0 / M_PI;
    } else if (target->rpy_deg) {
      const Eigen::Matrix3d RT = math::rotationFromRpyDeg(*target->rpy_deg);
      const double c = std::clamp(0.5 * ((RT.transpose() * tool.linear()).trace() - 1.0), -1.0, 1.0);
      out.angle_error_deg = std::acos(c) * 180.0 / M_PI;
    }
  }
  out.min_clearance = clearanceAt(poses);
  out.joint_limit_excess = limitExcess(q);

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd tau = torquesAt(poses, zero, zero);
  for (int j = 0; j < tau.size(); ++j)
    if (continuous_torque_[j] > 0.0)
      out.max_torque_ratio = std::max(out.max_torque_ratio, std::abs(tau[j]) / continuous_torque_[j]);
  return out;
}

// Inverse dynamics on the URDF's links at their poses, with the task's payload at the
// tool point when the file has no payload link.
Eigen::VectorXd DesignChecker::torquesAt(const std::vector<Eigen::Isometry3d>& poses, const Eigen::VectorXd& dq,
                                         const Eigen::VectorXd& ddq) const {
  std::vector<kinematics::WorldJoint> joints;
  std::vector<kinematics::WorldBody> bodies;
  int before = 0;  // revolute joints before link l
  for (std::size_t l = 0; l < urdf_.links.size(); ++l) {
    if (l > 0 && urdf_.joints[l - 1].revolute) {
      const Eigen::Isometry3d& child = poses[l];
      joints.push_back({child.translation(), child.linear() * urdf_.joints[l - 1].axis.normalized()});
      ++before;
    }
    const urdf::UrdfLink& link = urdf_.links[l];
    const Eigen::Matrix3d& R = poses[l].linear();
    bodies.push_back({before, link.mass, poses[l] * link.com, R * link.inertia * R.transpose()});
  }
  if (!urdf_payload_ && task_.payload > 0.0)
    bodies.push_back({before, task_.payload, poses[tip_].translation(), Eigen::Matrix3d::Zero()});
  return kinematics::newtonEuler(joints, bodies, dq, ddq, task_.gravity) + rotor_inertia_.cwiseProduct(ddq);
}

Eigen::VectorXd DesignChecker::staticTorques(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  return torquesAt(urdf_.linkPoses(q), zero, zero);
}

Eigen::VectorXd DesignChecker::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                       const Eigen::VectorXd& ddq) const {
  return torquesAt(urdf_.linkPoses(q), dq, ddq);
}

double DesignChecker::effort(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                             const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd) const {
  double sum = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < q.size() && k < t.size() && k < qd.size() && k < qdd.size(); ++k) {
    const double now = torques(q[k], qd[k], qdd[k]).squaredNorm();
    if (k > 0) sum += 0.5 * (previous + now) * (t[k] - t[k - 1]);
    previous = now;
  }
  return sum;
}

TargetCheck DesignChecker::checkTarget(int target, const Eigen::VectorXd& q) const {
  const task::Target& t = task_.targets.at(target);
  TargetCheck out;
  out.target = target;
  out.pose = check(q, &t);
  const bool angle_ok = !(t.tip_axis || t.rpy_deg) || out.pose.angle_error_deg <= t.tolerance.angle_deg;
  out.reached = out.pose.position_error <= t.tolerance.position && angle_ok && out.pose.min_clearance >= 0.0 &&
                out.pose.max_torque_ratio <= 1.0 && out.pose.joint_limit_excess <= 0.0 && loadsHold(loads_);
  return out;
}

double DesignChecker::limitExcess(const Eigen::VectorXd& q) const {
  return std::max(0.0, std::max((lower_ - q).maxCoeff(), (q - upper_).maxCoeff()));
}

double DesignChecker::limitExcess(const std::vector<Eigen::VectorXd>& states) const {
  double worst = 0.0;
  for (const auto& q : states) worst = std::max(worst, limitExcess(q));
  return worst;
}

double DesignChecker::trajectoryClearance(const std::vector<Eigen::VectorXd>& states) const {
  double best = std::numeric_limits<double>::infinity();
  if (world_.empty() || states.empty()) return best;
  best = clearanceAt(urdf_.linkPoses(states.front()));
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    const Eigen::VectorXd dq = states[k + 1] - states[k];
    const double sweep = dq.cwiseAbs().dot(reach_);
    double t = 0.0;
    while (t < 1.0) {
      const double c = clearanceAt(urdf_.linkPoses(states[k] + t * dq));
      best = std::min(best, c);
      // A floor on the step bounds the work; it can miss a dip of under 1e-5 sweep. Inside
      // an obstacle the depth is sampled at steps of 1 mm of sweep (or a tenth of the
      // depth): the deepest point, not the first one.
      const double step = c > 0.0 ? std::max(c / sweep, 1e-5) : std::max(0.1 * -c, 1e-3) / sweep;
      t = sweep > 0.0 ? std::min(1.0, t + step) : 1.0;
    }
    best = std::min(best, clearanceAt(urdf_.linkPoses(states[k + 1])));
  }
  return best;
}

double DesignChecker::toolPathLength(const std::vector<Eigen::VectorXd>& states) const {
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    const Eigen::VectorXd step = states[k + 1] - states[k];
    const int n = std::max(1, static_cast<int>(std::ceil(step.cwiseAbs().maxCoeff() / 0.005)));
    Eigen::Vector3d prev = urdf_.linkPoses(states[k])[tip_].translation();
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = urdf_.linkPoses(states[k] + step * (static_cast<double>(i) / n))[tip_].translation();
      length += (p - prev).norm();
      prev = p;
    }
  }
  return length;
}

}  // namespace modsynth::verify
