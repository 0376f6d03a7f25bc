#include "modsynth/urdf/urdf_writer.hpp"

#include <stdexcept>

#include <Eigen/Geometry>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"

namespace modsynth::urdf {
namespace {

// The base cylinders end this far above `clearance` from a mounting surface: the
// solver's rows keep the same 0.2 mm (constraints::Margins), so the URDF's six digits
// cannot put the capsule into the surface.
constexpr double kMountMargin = 2e-4;

::urdf::Pose toPose(const Eigen::Isometry3d& T) {
  ::urdf::Pose p;
  p.position = ::urdf::Vector3(T.translation().x(), T.translation().y(), T.translation().z());
  const Eigen::Quaterniond q(T.linear());
  p.rotation.setFromQuaternion(q.x(), q.y(), q.z(), q.w());
  return p;
}

Eigen::Isometry3d frame(const kinematics::ChainWorkspace& ws, int f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ws.R[f];
  T.translation() = ws.p[f];
  return T;
}

// Point masses of radius 2 cm, combined about their common centre of mass.
struct MassSum {
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  std::vector<std::pair<double, Eigen::Vector3d>> points;
  void add(double m, const Eigen::Vector3d& c) {
    if (m <= 0.0) return;
    mass += m;
    moment += m * c;
    points.emplace_back(m, c);
  }
  ::urdf::InertialSharedPtr inertial() const {
    if (mass <= 0.0) return nullptr;
    auto in = std::make_shared<::urdf::Inertial>();
    const Eigen::Vector3d com = moment / mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const auto& [m, c] : points) {
      const Eigen::Vector3d r = c - com;
      I += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
      I += 0.4 * m * 0.02 * 0.02 * Eigen::Matrix3d::Identity();
    }
    in->mass = mass;
    in->origin.position = ::urdf::Vector3(com.x(), com.y(), com.z());
    in->ixx = I(0, 0), in->iyy = I(1, 1), in->izz = I(2, 2);
    in->ixy = I(0, 1), in->ixz = I(0, 2), in->iyz = I(1, 2);
    return in;
  }
};

}  // namespace

std::string urdfText(const model::Chain& chain, const Eigen::VectorXd& d, const UrdfOptions& options) {
  // Frames at q = 0: a link's frame is the chain frame at its joint (which turns about
  // its own z, so the frame before and after the joint coincide at q = 0).
  kinematics::ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(chain.numJoints()), d);
  const int n = chain.numJoints();
  auto bodyOfFrame = [&](int f) {  // 0 = base_link, j + 1 = link after joint j
    int body = 0;
    for (int j = 0; j < n; ++j)
      if (chain.joint_motions[j] < f) body = j + 1;
    return body;
  };
  std::vector<Eigen::Isometry3d> body_frame(n + 1, Eigen::Isometry3d::Identity());
  for (int j = 0; j < n; ++j) body_frame[j + 1] = frame(ws, chain.joint_motions[j]);

  ::urdf::ModelInterface model;
  model.name_ = options.robot_name;
  std::vector<::urdf::LinkSharedPtr> links;
  for (int b = 0; b <= n; ++b) {
    auto link = std::make_shared<::urdf::Link>();
    link->name = b == 0 ? "base_link" : "link_" + std::to_string(b);
    links.push_back(link);
    model.links_[link->name] = link;
  }
  model.root_link_ = links[0];

  std::vector<MassSum> masses(n + 1);
  for (const auto& body : chain.bodies) {
    if (body.is_payload) continue;
    const int b = bodyOfFrame(body.frame);
    const double m = body.mass + (body.mass_variable >= 0 ? body.mass_slope * d[body.mass_variable] : 0.0);
    const Eigen::Vector3d world = ws.p[body.frame] + ws.R[body.frame] * body.com;
    masses[b].add(m, body_frame[b].inverse() * world);
  }
  for (int b = 0; b <= n; ++b) links[b]->inertial = masses[b].inertial();

  for (const auto& seg : chain.segments) {
    Eigen::Vector3d a = ws.p[seg.from], c = ws.p[seg.to];
    const int b = bodyOfFrame(seg.to);
    if (b == 0)  // the base link: leave out what touches the surface it is mounted on
      for (const double z0 : options.grounds) {
        const double floor = z0 + options.clearance + kMountMargin;
        if (a.z() < floor && c.z() < floor) a = c;
        else if (a.z() < floor) a = a + (floor - a.z()) / (c.z() - a.z()) * (c - a);
        else if (c.z() < floor) c = c + (floor - c.z()) / (a.z() - c.z()) * (a - c);
      }
    const double length = (c - a).norm();
    if (length < 1e-9) continue;
    const Eigen::Isometry3d T = geometry::segmentFrame(a, c);
    auto cyl = std::make_shared<::urdf::Cylinder>();
    cyl->radius = options.clearance;
    cyl->length = length;
    auto col = std::make_shared<::urdf::Collision>();
    col->geometry = cyl;
    col->origin = toPose(body_frame[b].inverse() * T);
    col->name = "segment_" + std::to_string(links[b]->collision_array.size() + 1);
    links[b]->collision_array.push_back(col);
    if (!links[b]->collision) links[b]->collision = col;
  }

  for (int j = 0; j < n; ++j) {
    auto joint = std::make_shared<::urdf::Joint>();
    joint->name = chain.joints[j].name;
    joint->type = ::urdf::Joint::REVOLUTE;
    joint->parent_link_name = links[j]->name;
    joint->child_link_name = links[j + 1]->name;
    joint->parent_to_joint_origin_transform = toPose(body_frame[j].inverse() * body_frame[j + 1]);
    joint->axis = ::urdf::Vector3(0, 0, 1);
    joint->limits = std::make_shared<::urdf::JointLimits>();
    joint->limits->lower = -2.0 * M_PI;
    joint->limits->upper = 2.0 * M_PI;
    joint->limits->effort = chain.joints[j].peak_torque;
    joint->limits->velocity = chain.joints[j].max_speed;
    model.joints_[joint->name] = joint;
  }
  auto tool = std::make_shared<::urdf::Link>();
  tool->name = kToolLink;
  model.links_[tool->name] = tool;
  auto tool_joint = std::make_shared<::urdf::Joint>();
  tool_joint->name = "tool_joint";
  tool_joint->type = ::urdf::Joint::FIXED;
  tool_joint->parent_link_name = links[n]->name;
  tool_joint->child_link_name = tool->name;
  tool_joint->parent_to_joint_origin_transform = toPose(body_frame[n].inverse() * frame(ws, chain.toolFrame()));
  model.joints_[tool_joint->name] = tool_joint;

  std::unique_ptr<TiXmlDocument> doc(::urdf::exportURDF(model));
  if (!doc) throw std::runtime_error("urdfdom could not export the design");
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc->Accept(&printer);
  return std::string("<?xml version=\"1.0\"?>\n") + printer.CStr();
}

}  // namespace modsynth::urdf
