#include "modsynth/urdf/urdf_writer.hpp"

#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/link_inertia.hpp"
#include "modsynth/model/catalog.hpp"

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

::urdf::InertialSharedPtr toInertial(const kinematics::LinkInertial& l) {
  if (l.mass <= 0.0) return nullptr;
  auto in = std::make_shared<::urdf::Inertial>();
  in->mass = l.mass;
  in->origin.position = ::urdf::Vector3(l.com.x(), l.com.y(), l.com.z());
  const Eigen::Matrix3d& I = l.inertia;
  in->ixx = I(0, 0), in->iyy = I(1, 1), in->izz = I(2, 2);
  in->ixy = I(0, 1), in->ixz = I(0, 2), in->iyz = I(1, 2);
  return in;
}

struct MaterialSpec {
  model::ShapeRole role;
  const char* part;      // in visual names
  const char* material;
};
struct Colour {
  const char* name;
  double r, g, b;
};
// HEBI's red housings, aluminium tubes, dark brackets and link ends, a blue tool.
constexpr Colour kColours[] = {
    {"housing", 0.70, 0.10, 0.10}, {"tube", 0.80, 0.80, 0.82}, {"bracket", 0.25, 0.25, 0.28}, {"tool", 0.15, 0.35, 0.80}};
constexpr MaterialSpec kParts[] = {{model::ShapeRole::Housing, "housing", "housing"},
                                   {model::ShapeRole::Tube, "tube", "tube"},
                                   {model::ShapeRole::LinkEnd, "link_end", "bracket"},
                                   {model::ShapeRole::Bracket, "bracket", "bracket"},
                                   {model::ShapeRole::Tool, "tool", "tool"}};

const MaterialSpec& partOf(model::ShapeRole role) {
  for (const auto& p : kParts)
    if (p.role == role) return p;
  return kParts[0];
}

// urdfdom 3 writes no visual names and repeats each material, with an empty texture,
// inside every visual: name the visuals, and let them refer to the robot's materials.
void tidyVisuals(TiXmlDocument& doc, const ::urdf::ModelInterface& model) {
  TiXmlElement* robot = doc.RootElement();
  for (TiXmlElement* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
    TiXmlElement* texture = m->FirstChildElement("texture");
    if (texture && !texture->Attribute("filename")) m->RemoveChild(texture);
  }
  for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const auto link = model.getLink(l->Attribute("name"));
    std::size_t i = 0;
    for (TiXmlElement* v = l->FirstChildElement("visual"); v && link && i < link->visual_array.size();
         v = v->NextSiblingElement("visual"), ++i) {
      v->SetAttribute("name", link->visual_array[i]->name);
      TiXmlElement* mat = v->FirstChildElement("material");
      if (!mat) continue;
      while (TiXmlNode* child = mat->FirstChild()) mat->RemoveChild(child);
    }
  }
}

}  // namespace

std::string urdfText(const model::Chain& chain, const Eigen::VectorXd& d, const UrdfOptions& options) {
  // Frames at q = 0: a link's frame is the chain frame at its joint (which turns about
  // its own z, so the frame before and after the joint coincide at q = 0).
  kinematics::ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(chain.numJoints()), d);
  const int n = chain.numJoints();
  auto bodyOfFrame = [&](int f) { return kinematics::linkOfFrame(chain, f); };  // 0 = base_link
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

  const std::vector<kinematics::LinkInertial> inertials = kinematics::linkInertials(chain, d, false);
  for (int b = 0; b <= n; ++b) links[b]->inertial = toInertial(inertials[b]);

  // Visual geometry: every solid of every module, named after its module.
  for (const auto& c : kColours) {
    auto mat = std::make_shared<::urdf::Material>();
    mat->name = c.name;
    mat->color.init(fmt::format("{} {} {} 1", c.r, c.g, c.b));
    model.materials_[mat->name] = mat;
  }
  std::vector<int> shapes_of_module(chain.modules.size(), 0);
  for (const auto& sh : chain.shapes) {
    auto visual = std::make_shared<::urdf::Visual>();
    int b = 0;
    if (sh.kind == model::Shape::Kind::Box) {
      b = bodyOfFrame(sh.frame);
      auto box = std::make_shared<::urdf::Box>();
      box->dim = ::urdf::Vector3(sh.size.x(), sh.size.y(), sh.size.z());
      visual->geometry = box;
      Eigen::Isometry3d T = frame(ws, sh.frame);
      T.translation() += ws.R[sh.frame] * sh.center;
      visual->origin = toPose(body_frame[b].inverse() * T);
    } else {
      b = bodyOfFrame(std::max(sh.frame, sh.to));
      const Eigen::Vector3d a = ws.p[sh.frame], c = ws.p[sh.to];
      if ((c - a).norm() < 1e-9) continue;
      auto cyl = std::make_shared<::urdf::Cylinder>();
      cyl->radius = sh.radius;
      cyl->length = (c - a).norm();
      visual->geometry = cyl;
      visual->origin = toPose(body_frame[b].inverse() * geometry::segmentFrame(a, c));
    }
    const int module = std::max(sh.module, 0);
    visual->name = fmt::format("module_{}_{}_{}", module + 1, partOf(sh.role).part, ++shapes_of_module[module]);
    visual->material_name = partOf(sh.role).material;
    visual->material = model.materials_[visual->material_name];
    links[b]->visual_array.push_back(visual);
    if (!links[b]->visual) links[b]->visual = visual;
  }

  for (int s = 0; s < static_cast<int>(chain.segments.size()); ++s) {
    const model::Segment& seg = chain.segments[s];
    Eigen::Vector3d a = ws.p[seg.from], c = ws.p[seg.to];
    const int b = bodyOfFrame(seg.to);
    // The base, and what turns in place on the first joint's axis: leave out what
    // touches the surface the arm is mounted on (the same at every joint angle).
    if (chain.fixedToMount(s))
      for (const auto& [normal, offset] : options.planes) {
        const double floor = offset + options.clearance + kMountMargin;
        const double ha = normal.dot(a), hc = normal.dot(c);
        if (ha < floor && hc < floor) a = c;
        else if (ha < floor) a = a + (floor - ha) / (hc - ha) * (c - a);
        else if (hc < floor) c = c + (floor - hc) / (ha - hc) * (a - c);
      }
    const double length = (c - a).norm();
    if (length < 1e-9) continue;
    const Eigen::Isometry3d T = geometry::segmentFrame(a, c);
    auto cyl = std::make_shared<::urdf::Cylinder>();
    cyl->radius = chain.capsuleRadius(s, options.clearance);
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
    const model::JointInfo& info = chain.joints[j];
    joint->limits->lower = info.lower;
    joint->limits->upper = info.upper;
    joint->limits->effort = (options.peak_effort && info.peak_torque > 0.0) || !(info.continuous_torque > 0.0)
                                ? info.peak_torque
                                : info.continuous_torque;
    joint->limits->velocity = info.max_speed > 0.0 ? info.max_speed : model::kDefaultMaxSpeed;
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
  // The task's payload: a point mass at the tool point, on a link of its own.
  if (const double payload = chain.payloadMass(); payload > 0.0) {
    auto link = std::make_shared<::urdf::Link>();
    link->name = kPayloadLink;
    link->inertial = toInertial({payload, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()});
    model.links_[link->name] = link;
    auto joint = std::make_shared<::urdf::Joint>();
    joint->name = "payload_joint";
    joint->type = ::urdf::Joint::FIXED;
    joint->parent_link_name = tool->name;
    joint->child_link_name = link->name;
    model.joints_[joint->name] = joint;
  }

  std::unique_ptr<TiXmlDocument> doc(::urdf::exportURDF(model));
  if (!doc) throw std::runtime_error("urdfdom could not export the design");
  tidyVisuals(*doc, model);
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc->Accept(&printer);
  return std::string("<?xml version=\"1.0\"?>\n") + printer.CStr();
}

}  // namespace modsynth::urdf
