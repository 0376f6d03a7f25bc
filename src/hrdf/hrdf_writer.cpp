#include "modsynth/hrdf/hrdf_writer.hpp"

#include <fmt/format.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/math/rotation.hpp"

namespace modsynth::hrdf {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out;
}

std::string matrix(const Eigen::Matrix3d& R) {  // row-major, as HRDF reads a rotation
  return fmt::format("{:.12g} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g}", R(0, 0), R(0, 1),
                     R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}

std::string vector(const Eigen::Vector3d& v) { return fmt::format("{:.12g} {:.12g} {:.12g}", v.x(), v.y(), v.z()); }

const char* interfaceName(model::LinkInterface i) { return i == model::LinkInterface::Inline ? "Inline" : "RightAngle"; }

}  // namespace

std::optional<std::string> hrdfText(const model::Catalog& catalog, const model::Chain& chain, const Eigen::VectorXd& d,
                                    const std::string& description) {
  std::vector<const model::ModuleSpec*> specs;
  for (const auto& name : chain.modules) {
    const model::ModuleSpec* s = catalog.find(name);
    if (s == nullptr || s->hrdf.empty() || s->type == model::ModuleType::DhModule) return std::nullopt;
    specs.push_back(s);
  }
  // The base frame: the pose after the base's own motions (module -1), at this design.
  kinematics::ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(chain.numJoints()), d);
  int base_frame = 0;
  while (base_frame < static_cast<int>(chain.motions.size()) && chain.motions[base_frame].module < 0) ++base_frame;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<!-- Written by modsynth; the format: https://github.com/HebiRobotics/hebi-hrdf -->\n";
  out += fmt::format("<robot version=\"1.6.0\" trans=\"{}\" rot=\"{}\" description=\"{}\">\n",
                     vector(ws.p[base_frame]), matrix(ws.R[base_frame]), escaped(description));
  // The task's payload: a point mass at the tool point, as a rigid body just before the
  // end effector (its centre of mass at the end effector's output), or after the last
  // element when there is none.
  const double payload = chain.payloadMass();
  auto payloadBody = [&](const Eigen::Vector3d& at) {
    return fmt::format("  <rigid-body mass=\"{:.12g}\" com_trans=\"{}\" tag=\"payload\"/>\n", payload, vector(at));
  };
  bool payload_written = payload <= 0.0;
  int joint = 0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const model::ModuleSpec& s = *specs[i];
    switch (s.type) {
      case model::ModuleType::Actuator:
        out += fmt::format("  <actuator type=\"{}\" tag=\"{}\"/>\n", escaped(s.hrdf), chain.joints.at(joint++).name);
        break;
      case model::ModuleType::Link: {
        double extension = 0.0, twist = 0.0;
        for (const auto& m : chain.motions) {
          if (m.module != static_cast<int>(i)) continue;
          if (m.type == model::MotionType::DesignTranslation) extension = d[m.variable];
          if (m.type == model::MotionType::DesignRotation) twist = d[m.variable];
        }
        out += fmt::format("  <link type=\"{}\" extension=\"{:.12g}\" twist=\"{:.12g}\" input=\"{}\" output=\"{}\"/>\n",
                           escaped(s.hrdf), extension, twist, interfaceName(s.input), interfaceName(s.output));
        break;
      }
      case model::ModuleType::Bracket: out += fmt::format("  <bracket type=\"{}\"/>\n", escaped(s.hrdf)); break;
      case model::ModuleType::EndEffector:
        if (!payload_written) out += payloadBody(s.xyz), payload_written = true;
        if (s.hrdf == "Custom")
          out += fmt::format("  <end-effector type=\"Custom\" mass=\"{:.12g}\" com_trans=\"{}\" output_trans=\"{}\" "
                             "output_rot=\"{}\"/>\n",
                             s.mass, vector(s.com), vector(s.xyz), matrix(math::rotationFromRpy(s.rpy)));
        else
          out += fmt::format("  <end-effector type=\"{}\"/>\n", escaped(s.hrdf));
        break;
      case model::ModuleType::DhModule:
      case model::ModuleType::Composed: return std::nullopt;
    }
  }
  if (!payload_written) out += payloadBody(Eigen::Vector3d::Zero());
  out += "</robot>\n";
  return out;
}

}  // namespace modsynth::hrdf
