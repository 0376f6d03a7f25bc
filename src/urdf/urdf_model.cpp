#include "modsynth/urdf/urdf_model.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

namespace modsynth::urdf {
namespace {

Eigen::Isometry3d fromPose(const ::urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return T;
}

UrdfVisual readVisual(const ::urdf::Visual& v) {
  UrdfVisual out;
  out.name = v.name;
  out.origin = fromPose(v.origin);
  if (v.material) out.rgba = Eigen::Vector4d(v.material->color.r, v.material->color.g, v.material->color.b, v.material->color.a);
  if (!v.geometry) return out;
  switch (v.geometry->type) {
    case ::urdf::Geometry::BOX: {
      const auto& b = static_cast<const ::urdf::Box&>(*v.geometry).dim;
      out.kind = UrdfVisual::Kind::Box;
      out.size = Eigen::Vector3d(b.x, b.y, b.z);
      break;
    }
    case ::urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const ::urdf::Cylinder&>(*v.geometry);
      out.kind = UrdfVisual::Kind::Cylinder;
      out.radius = c.radius, out.length = c.length;
      break;
    }
    case ::urdf::Geometry::SPHERE:
      out.kind = UrdfVisual::Kind::Sphere;
      out.radius = static_cast<const ::urdf::Sphere&>(*v.geometry).radius;
      break;
    default:
      break;
  }
  return out;
}

UrdfLink readLink(const ::urdf::Link& l) {
  UrdfLink out;
  out.name = l.name;
  if (l.inertial) {
    out.mass = l.inertial->mass;
    const auto& o = l.inertial->origin.position;
    out.com = Eigen::Vector3d(o.x, o.y, o.z);
    const auto& in = *l.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d R = fromPose(in.origin).linear();
    out.inertia = R * I * R.transpose();
  }
  for (const auto& v : l.visual_array)
    if (v) out.visuals.push_back(readVisual(*v));
  for (const auto& c : l.collision_array) {
    if (!c || !c->geometry || c->geometry->type != ::urdf::Geometry::CYLINDER) continue;
    const auto& cyl = static_cast<const ::urdf::Cylinder&>(*c->geometry);
    out.cylinders.push_back({fromPose(c->origin), cyl.radius, cyl.length});
  }
  return out;
}

}  // namespace

int UrdfModel::numRevolute() const {
  int n = 0;
  for (const auto& j : joints) n += j.revolute;
  return n;
}

int UrdfModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Isometry3d> UrdfModel::linkPoses(const Eigen::VectorXd& q) const {
  if (q.size() != numRevolute())
    throw std::invalid_argument("linkPoses: " + std::to_string(q.size()) + " angles for " +
                                std::to_string(numRevolute()) + " joints");
  std::vector<Eigen::Isometry3d> poses(links.size(), Eigen::Isometry3d::Identity());
  int qi = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    Eigen::Isometry3d T = poses[j] * joints[j].origin;
    if (joints[j].revolute) T = T * Eigen::AngleAxisd(q[qi++], joints[j].axis.normalized());
    poses[j + 1] = T;
  }
  return poses;
}

UrdfModel readUrdf(const std::string& xml) {
  // urdfdom logs its parse errors through console_bridge, quoting the file at times:
  // the one-line error below says what matters, and quotes nothing.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const ::urdf::ModelInterfaceSharedPtr m = ::urdf::parseURDF(xml);
  if (!m) throw std::runtime_error("urdfdom could not parse the URDF");
  UrdfModel out;
  ::urdf::LinkConstSharedPtr link = m->getRoot();
  out.links.push_back(readLink(*link));
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() != 1) throw std::runtime_error("link '" + link->name + "' branches: not a serial chain");
    const ::urdf::Joint& j = *link->child_joints[0];
    UrdfJoint uj;
    uj.name = j.name;
    if (j.type == ::urdf::Joint::REVOLUTE || j.type == ::urdf::Joint::CONTINUOUS) uj.revolute = true;
    else if (j.type != ::urdf::Joint::FIXED) throw std::runtime_error("joint '" + j.name + "' is neither revolute nor fixed");
    uj.origin = fromPose(j.parent_to_joint_origin_transform);
    uj.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (j.limits) {
      uj.lower = j.limits->lower, uj.upper = j.limits->upper;
      uj.effort = j.limits->effort, uj.velocity = j.limits->velocity;
    }
    out.joints.push_back(uj);
    link = m->getLink(j.child_link_name);
    out.links.push_back(readLink(*link));
  }
  return out;
}

UrdfModel readUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open URDF");
  std::ostringstream ss;
  ss << in.rdbuf();
  return readUrdf(ss.str());
}

}  // namespace modsynth::urdf
