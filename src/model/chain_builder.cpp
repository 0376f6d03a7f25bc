#include "modsynth/model/chain_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "modsynth/math/rotation.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/model/joint_range.hpp"

namespace modsynth::model {
namespace {

// Appends motions and bodies, and keeps the centre line: every motion that moves the
// origin closes a segment from the last point of the centre line to the new origin.
class Assembler {
 public:
  explicit Assembler(Chain& chain) : chain_(chain) {}

  void fixed(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, int module, bool centre_line = true) {
    Motion m;
    m.type = MotionType::Fixed;
    m.rotation = R;
    m.translation = t;
    m.module = module;
    push(m, centre_line && t.norm() > 0.0 && module >= 0);
  }
  /// A capsule rigid with the current frame, from a to b (its axes): the chain steps to
  /// a, along to b (the segment), and back.
  void capsule(const BodyCapsule& c, int module) {
    fixed(Eigen::Matrix3d::Identity(), c.a, module, false);
    last_point_ = currentFrame();
    fixed(Eigen::Matrix3d::Identity(), c.b - c.a, module);
    chain_.segments.back().radius = c.radius;
    fixed(Eigen::Matrix3d::Identity(), -(c.a + (c.b - c.a)), module, false);
  }
  void fixedTranslation(const Eigen::Vector3d& t, int module) {
    fixed(Eigen::Matrix3d::Identity(), t, module);
  }
  void joint(int module, const ModuleSpec& spec, const Range& task_limits) {
    JointInfo info;
    info.continuous_torque = spec.continuous_torque;
    info.peak_torque = spec.peak_torque;
    info.max_speed = spec.max_speed;
    info.max_acceleration = spec.max_acceleration;
    info.rotor_inertia = spec.rotor_inertia;
    joint(module, spec.name, info, spec.position_limits, task_limits);
  }
  /// A composed module's joint: its torque limit is what friction leaves of its peak.
  void joint(int module, const std::string& module_name, const ComposedJoint& j, const Range& task_limits) {
    JointInfo info;
    info.continuous_torque = info.peak_torque = j.torqueBudget();
    info.max_speed = j.max_speed;
    info.max_acceleration = j.max_acceleration;
    info.rotor_inertia = j.rotor_inertia;
    if (j.peak_torque > 0.0 && info.continuous_torque <= 0.0)
      throw std::invalid_argument("module '" + module_name + "': friction takes all of a joint's peak torque");
    joint(module, module_name, info, j.position_limits, task_limits);
  }
  void joint(int module, const std::string& module_name, JointInfo info, const Range& own_limits,
             const Range& task_limits) {
    info.name = "joint_" + std::to_string(chain_.joints.size() + 1);
    info.module = module;
    info.module_name = module_name;
    const Range limits = meet(own_limits, task_limits);
    info.lower = limits.min;
    info.upper = limits.max;
    if (!leavesRoom(limits))
      throw std::invalid_argument("module '" + module_name + "': its position limits and robot.joint_limits leave no range");
    Motion m;
    m.type = MotionType::Joint;
    m.axis = 2;
    m.variable = static_cast<int>(chain_.joints.size());
    m.module = module;
    chain_.joints.push_back(info);
    push(m, false);
  }
  /// A design motion; returns the design index. A variable whose bounds are equal is
  /// still a variable (bounds make it constant), which keeps parameter names stable.
  int design(MotionType type, int axis, const std::string& name, Range bounds, bool is_length,
             int module) {
    DesignVariable v;
    v.name = name;
    v.lower = bounds.min;
    v.upper = bounds.max;
    v.is_length = is_length;
    Motion m;
    m.type = type;
    m.axis = axis;
    m.variable = static_cast<int>(chain_.design.size());
    m.module = module;
    chain_.design.push_back(v);
    push(m, type == MotionType::DesignTranslation && module >= 0);
    return m.variable;
  }
  /// A body at the current frame (the frame after the last motion pushed).
  void body(double mass, const Eigen::Vector3d& com, int module, int mass_variable = -1,
            double mass_slope = 0.0, const Eigen::Matrix3d& inertia = Eigen::Matrix3d::Zero()) {
    if (mass <= 0.0 && mass_slope == 0.0) return;
    Body b;
    b.frame = currentFrame();
    b.mass = mass;
    b.com = com;
    b.inertia = inertia;
    b.module = module;
    b.mass_variable = mass_variable;
    b.mass_slope = mass_slope;
    chain_.bodies.push_back(b);
  }
  int currentFrame() const { return static_cast<int>(chain_.motions.size()); }
  int lastBody() const { return static_cast<int>(chain_.bodies.size()) - 1; }

  /// A box in the current frame; none when its size is zero.
  void box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, ShapeRole role, int module) {
    if (!(size.array() > 0.0).all()) return;
    Shape sh;
    sh.kind = Shape::Kind::Box;
    sh.role = role;
    sh.frame = currentFrame();
    sh.center = center;
    sh.size = size;
    sh.module = module;
    chain_.shapes.push_back(sh);
  }
  /// A tube from the origin of frame `from` to the current frame's; returns its index
  /// (-1 without a radius).
  int tube(int from, double radius, int module) {
    if (!(radius > 0.0)) return -1;
    Shape sh;
    sh.kind = Shape::Kind::Cylinder;
    sh.role = ShapeRole::Tube;
    sh.frame = from;
    sh.to = currentFrame();
    sh.radius = radius;
    sh.module = module;
    chain_.shapes.push_back(sh);
    return static_cast<int>(chain_.shapes.size()) - 1;
  }
  void setShape(int body, int shape) {
    if (body >= 0) chain_.bodies[body].shape = shape;
  }

 private:
  // The base (module -1) places the arm: it moves where the centre line starts but
  // is no link of the arm, so it adds no segment.
  void push(const Motion& m, bool adds_segment) {
    chain_.motions.push_back(m);
    if (adds_segment) chain_.segments.push_back({last_point_, currentFrame(), m.module});
    if (adds_segment || m.module < 0) last_point_ = currentFrame();
  }
  Chain& chain_;
  int last_point_ = 0;
};

void addBase(Assembler& as, const BasePlacement& base) {
  if (base.free) {
    const char* names[3] = {"base.x", "base.y", "base.z"};
    for (int a = 0; a < 3; ++a)
      as.design(MotionType::DesignTranslation, a, names[a], {base.region_min[a], base.region_max[a]},
                false, -1);
    if (base.rpy.norm() > 0.0) as.fixed(math::rotationFromRpy(base.rpy), Eigen::Vector3d::Zero(), -1);
  } else if (base.position.norm() > 0.0 || base.rpy.norm() > 0.0) {
    as.fixed(math::rotationFromRpy(base.rpy), base.position, -1);
  }
}

// The module's inertia about its COM: the catalog's (ixx, iyy, izz, ixy, ixz, iyz), or
// where it gives none, that of its box as a uniform solid.
Eigen::Matrix3d inertiaMatrix(const ModuleSpec& s) {
  const auto& i = s.inertia;
  Eigen::Matrix3d m;
  m << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  if (m.isZero() && (s.box_size.array() > 0.0).all()) {
    const Eigen::Vector3d e2 = s.box_size.cwiseAbs2();
    m = (s.mass / 12.0) * Eigen::Vector3d(e2.y() + e2.z(), e2.x() + e2.z(), e2.x() + e2.y()).asDiagonal();
  }
  return m;
}

}  // namespace

Chain buildChain(const Catalog& catalog, const std::vector<std::string>& modules,
                 const ChainOptions& options) {
  if (options.link_length.min > options.link_length.max)
    throw std::invalid_argument("buildChain: link_length min > max");
  Chain chain;
  chain.modules = modules;
  Assembler as(chain);
  addBase(as, options.base);

  const int n = static_cast<int>(modules.size());
  int links = 0;
  int dh_modules = 0;
  for (const auto& name : modules) {
    const ModuleSpec* s = catalog.find(name);
    if (s != nullptr && s->type == ModuleType::DhModule) ++dh_modules;
  }
  for (int i = 0; i < n; ++i) {
    const ModuleSpec* spec = catalog.find(modules[i]);
    if (spec == nullptr)
      throw std::invalid_argument("unknown module '" + modules[i] + "' in catalog '" + catalog.name + "'");
    const ModuleSpec& s = *spec;
    if (dh_modules > 0 && s.type != ModuleType::DhModule)
      throw std::invalid_argument("module '" + s.name + "' cannot follow or precede dh modules");
    if ((s.type == ModuleType::Composed) != (catalog.find(modules[0])->type == ModuleType::Composed))
      throw std::invalid_argument("module '" + s.name + "' cannot be mixed with modules of another kind");
    switch (s.type) {
      case ModuleType::DhModule: {
        // Campos et al. Def. 1: rotate about z_j, offset d along z_j, link r_j along x,
        // then the twist alpha_{j+1} about the link (none after the last module).
        ++links;
        const std::string link = "link_" + std::to_string(links);
        as.joint(i, s, options.joint_limits);
        as.box(s.box_center, s.box_size, ShapeRole::Housing, i);
        as.fixedTranslation(Eigen::Vector3d(0, 0, s.offset), i);
        const int link_start = as.currentFrame();
        as.design(MotionType::DesignTranslation, 0, link + ".length", options.link_length, true, i);
        as.tube(link_start, s.tube_radius, i);
        if (links < dh_modules) as.design(MotionType::DesignRotation, 0, link + ".twist", s.twist, false, i);
        break;
      }
      case ModuleType::Actuator: {
        // The housing stays with the input side; the output turns about local z.
        as.body(s.mass, s.com, i, -1, 0.0, inertiaMatrix(s));
        as.box(s.box_center, s.box_size, ShapeRole::Housing, i);
        as.fixedTranslation(Eigen::Vector3d(0, 0, s.offset), i);
        as.joint(i, s, options.joint_limits);
        break;
      }
      case ModuleType::Link: {
        // HRDF link (hebi_description link.xacro, HEBI's API): a right-angle input goes up
        // edge_to_center, then the tube runs `extension` along x and the output turns by
        // `twist` about it; an inline input runs the tube along z and turns about z. A
        // right-angle output ends edge_to_center above the tube, an inline one on its
        // axis (Ry(+-pi/2) turns the output's z onto or off the tube). The tube's mass is
        // split between its two ends: the same static moments as all of it at its middle;
        // both halves name the tube, whose solid gives the URDF its inertia. A
        // right-angle end is drawn as a block from the face to the far side of the tube.
        ++links;
        const std::string link = "link_" + std::to_string(links);
        const bool inline_in = s.input == LinkInterface::Inline, inline_out = s.output == LinkInterface::Inline;
        const int axis = inline_in ? 2 : 0;
        const double fixed_mass = s.mass_base + s.mass_per_length * s.mass_length_offset;
        const double e = s.edge_to_center, r = s.tube_radius;
        const Eigen::Vector3d block(2.0 * r, 2.0 * r, e + r);
        if (!inline_in) {
          as.box(Eigen::Vector3d(0, 0, 0.5 * (e + r)), block, ShapeRole::LinkEnd, i);
          as.fixedTranslation(Eigen::Vector3d(0, 0, e), i);
        }
        const int tube_start = as.currentFrame();
        const int ext_var = static_cast<int>(chain.design.size());
        as.body(0.5 * fixed_mass, Eigen::Vector3d::Zero(), i, ext_var, 0.5 * s.mass_per_length);
        const int first_half = as.lastBody();
        as.design(MotionType::DesignTranslation, axis, link + ".extension", options.link_length, true, i);
        as.body(0.5 * fixed_mass, Eigen::Vector3d::Zero(), i, ext_var, 0.5 * s.mass_per_length);
        const int tube = as.tube(tube_start, r, i);
        as.setShape(first_half, tube);
        as.setShape(as.lastBody(), tube);
        as.design(MotionType::DesignRotation, axis, link + ".twist", s.twist, false, i);
        if (inline_in && !inline_out) {
          as.fixed(Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix(), Eigen::Vector3d::Zero(), i);
          as.fixedTranslation(Eigen::Vector3d(0, 0, s.edge_to_center), i);
        } else if (!inline_in && inline_out) {
          as.fixed(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix(), Eigen::Vector3d::Zero(), i);
        } else if (!inline_in) {
          as.fixedTranslation(Eigen::Vector3d(0, 0, s.edge_to_center), i);
        }
        if (!inline_out) as.box(Eigen::Vector3d(0, 0, -0.5 * (e + r)), block, ShapeRole::LinkEnd, i);
        break;
      }
      case ModuleType::Composed: {
        // A Timor module: its steps from the input connector (model/catalog.hpp).
        if (i == 0 && s.connector_in.type != "base")
          throw std::invalid_argument("module '" + s.name + "' cannot be first: the arm starts with a base module");
        // Its body capsules are the arm's geometry (no centre line).
        chain.body_capsules = true;
        for (const ComposedStep& st : s.steps) {
          if (st.kind == ComposedStep::Kind::Fixed) as.fixed(st.rotation, st.translation, i, false);
          if (st.kind == ComposedStep::Kind::Joint) as.joint(i, s.name, st.joint, options.joint_limits);
          if (st.kind == ComposedStep::Kind::Body) {
            as.body(st.mass, st.com, i, -1, 0.0, st.inertia);
            as.box(st.box_center, st.box_size, ShapeRole::Housing, i);
            for (const BodyCapsule& c : st.capsules) as.capsule(c, i);
          }
        }
        break;
      }
      case ModuleType::Bracket:
      case ModuleType::EndEffector: {
        if (s.type == ModuleType::EndEffector && i != n - 1)
          throw std::invalid_argument("end effector '" + s.name + "' must be the last module");
        as.body(s.mass, s.com, i, -1, 0.0, inertiaMatrix(s));
        as.box(s.box_center, s.box_size, s.type == ModuleType::Bracket ? ShapeRole::Bracket : ShapeRole::Tool, i);
        as.fixed(math::rotationFromRpy(s.rpy), s.xyz, i);
        break;
      }
    }
  }
  if (chain.joints.empty()) throw std::invalid_argument("the module sequence has no joint");
  if (options.payload > 0.0) {
    as.body(options.payload, Eigen::Vector3d::Zero(), -1);
    chain.bodies.back().is_payload = true;
  }
  for (int i = 0; i < n; ++i) {
    const double limit = maxCarriedMass(*catalog.find(modules[i]), options.max_carried_mass);
    if (std::isfinite(limit)) chain.carried_limits.push_back({i, limit});
  }
  chain.index();
  return chain;
}

}  // namespace modsynth::model
