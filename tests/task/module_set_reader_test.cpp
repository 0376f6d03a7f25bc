// Timor module sets read as catalogs: the shipped sets, a small set whose chain is
// checked against its closed form, Timor's mating rule, and one line naming file, line
// and key for what is refused.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/module_interfaces.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::task {
namespace {

namespace fs = std::filesystem;

const fs::path kSets = fs::path(MODSYNTH_SOURCE_DIR) / "data" / "catalogs" / "timor";

TEST(ModuleSet, ImprovIsReadWhole) {
  const model::Catalog c = loadCatalogFile((kSets / "IMPROV" / "modules.json").string());
  EXPECT_EQ(c.name, "IMPROV");
  EXPECT_EQ(c.modules.size(), 16u);
  EXPECT_TRUE(c.left_out.empty());
  const model::ModuleSpec* pb = c.find("21");
  ASSERT_NE(pb, nullptr);
  EXPECT_EQ(pb->numJoints(), 2);
  EXPECT_EQ(pb->connector_in.id, "21_proximal_connector");
  EXPECT_EQ(pb->connector_out.id, "21_distal_connector");
  // The weaker of the file's two joints: peak 75.504 N m less friction at 1.2566 rad/s
  // (joint 1: Coulomb 7.14 N m, viscous 15.68 N m s; joint 2: 5.1, 13.91).
  EXPECT_NEAR(pb->continuous_torque, std::min(75.504 - 7.14 - 15.68 * 1.2566, 75.504 - 5.1 - 13.91 * 1.2566), 1e-9);
  // Its bodies' geometry: a cylinder (r 0.045, 0.045 long, 0.0225 up), a sphere
  // (r 0.09) and a cylinder, each held by one capsule.
  std::vector<model::BodyCapsule> caps;
  for (const auto& st : pb->steps) caps.insert(caps.end(), st.capsules.begin(), st.capsules.end());
  ASSERT_EQ(caps.size(), 3u);
  EXPECT_DOUBLE_EQ(caps[0].radius, 0.045);
  EXPECT_LT((caps[0].a - Eigen::Vector3d(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((caps[0].b - Eigen::Vector3d(0, 0, 0.045)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(caps[1].radius, 0.09);
  EXPECT_TRUE(model::fitsAfter(*c.find("1"), *pb));
  EXPECT_TRUE(model::fitsAfter(*pb, *c.find("14")));
  EXPECT_FALSE(model::fitsAfter(*c.find("101"), *pb));  // an eef connector ends the arm
}

TEST(ModuleSet, PrismaticModulesAreLeftOutWithALine) {
  const model::Catalog c = loadCatalogFile((kSets / "geometric_primitive_modules" / "modules.json").string());
  EXPECT_EQ(c.modules.size(), 9u);
  ASSERT_EQ(c.left_out.size(), 1u);
  EXPECT_NE(c.left_out[0].find("modules[0]: module left out: joint of type 'prismatic'"), std::string::npos)
      << c.left_out[0];
}

const char* kPose = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
const char* kFlip = "[[1,0,0,0],[0,-1,0,0],[0,0,-1,0],[0,0,0,1]]";  // a female connector: z into the body

std::string smallSet(const std::string& joint_parent = "a") {
  return std::string(R"({"modules": [
 {"header": {"ID": "b"}, "bodies": [{"ID": "b", "mass": 0, "connectors": [
   {"ID": "floor", "gender": "f", "type": "base", "size": [], "pose": )") + kFlip + R"(},
   {"ID": "top", "gender": "m", "type": "c", "size": [1], "pose": [[1,0,0,0],[0,1,0,0],[0,0,1,0.1],[0,0,0,1]]}]}],
  "joints": []},
 {"header": {"ID": "j"}, "bodies": [
   {"ID": "a", "mass": 1, "connectors": [{"ID": "in", "gender": "f", "type": "c", "size": [1], "pose": )" + kFlip + R"(}]},
   {"ID": "z", "mass": 1, "connectors": [{"ID": "out", "gender": "m", "type": "eef", "size": [],
     "pose": [[1,0,0,0.3],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}],
  "joints": [{"ID": "q", "parent": ")" + joint_parent + R"(", "child": "z", "type": "revolute",
    "poseParent": [[1,0,0,0],[0,1,0,0],[0,0,1,0.2],[0,0,0,1]], "poseChild": )" + kPose + R"(,
    "limits": {"positionLower": -3, "positionUpper": 3, "peakTorque": 10, "velocity": 2, "acceleration": "Infinity"},
    "frictionCoulomb": 1, "frictionViscous": 0.5}]}]}
)";
}

std::string write(const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("modsynth-set-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "modules.json";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return file.string();
}

TEST(ModuleSet, ChainFollowsTimorsConventions) {
  const model::Catalog c = loadCatalogFile(write(smallSet()));
  const model::Chain chain = model::buildChain(c, {"b", "j"}, {});
  ASSERT_EQ(chain.numJoints(), 1);
  EXPECT_DOUBLE_EQ(chain.joints[0].continuous_torque, 10.0 - 1.0 - 0.5 * 2.0);  // friction's reserve
  EXPECT_DOUBLE_EQ(chain.joints[0].lower, -3.0);
  kinematics::ChainWorkspace ws(chain);
  const double q = 0.7;
  kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Constant(1, q), Eigen::VectorXd());
  // Closed form: the base stands on the world (connectors meet turned by pi about x),
  // its top 0.1 up; the joint 0.2 above the module's input turns about z; the tool
  // 0.3 along the turned x.
  const Eigen::Vector3d tool(0.3 * std::cos(q), 0.3 * std::sin(q), 0.3);
  EXPECT_LT((ws.p[chain.toolFrame()] - tool).norm(), 1e-12);
  EXPECT_LT((ws.R[chain.toolFrame()] - Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-12);
  EXPECT_THROW(model::buildChain(c, {"j"}, {}), std::invalid_argument);  // no base first
}

TEST(ModuleSet, BadJointNamesFileLineAndKey) {
  try {
    loadCatalogFile(write(smallSet("nobody")));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("modules.json:10:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("modules[1].joints[0].parent: no body 'nobody'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace modsynth::task
