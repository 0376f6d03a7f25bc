// Catalog contents and the chains they compile to.
#include "modsynth/model/chain_builder.hpp"

#include <gtest/gtest.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/model/joint_range.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::model {
namespace {

TEST(Catalogs, HebiCatalogCarriesThePublishedFigures) {
  const Catalog c = task::loadBuiltinCatalog("hebi-x");
  struct Row { const char* name; double mass, peak, cont; };
  const Row rows[] = {{"X5-1", 0.315, 2.5, 1.3}, {"X5-4", 0.335, 7, 4},  {"X5-9", 0.360, 13, 9},
                      {"X8-3", 0.460, 7, 3},     {"X8-9", 0.480, 20, 9}, {"X8-16", 0.500, 38, 16}};
  for (const Row& r : rows) {
    const ModuleSpec* m = c.find(r.name);
    ASSERT_NE(m, nullptr) << r.name;
    EXPECT_EQ(m->type, ModuleType::Actuator);
    EXPECT_DOUBLE_EQ(m->mass, r.mass) << r.name;
    EXPECT_DOUBLE_EQ(m->peak_torque, r.peak) << r.name;
    EXPECT_DOUBLE_EQ(m->continuous_torque, r.cont) << r.name;
    EXPECT_DOUBLE_EQ(m->offset, r.name[1] == '5' ? 0.03105 : 0.0451) << r.name;
  }
  ASSERT_NE(c.find("link"), nullptr);
  ASSERT_NE(c.find("end-effector"), nullptr);
  EXPECT_DOUBLE_EQ(c.find("X5LightLeft")->mass, 0.100);
  EXPECT_DOUBLE_EQ(c.find("X5HeavyRightOutside")->mass, 0.215);
}

// The tool frame of one actuator and one more element at zero angles, against what
// HEBI's own robot-model API (hebi-py 2.16.1, an independent implementation) gives for
// the same HRDF: <actuator type="X5-9"/><ELEMENT/><end-effector/>.
TEST(Catalogs, EveryElementMatchesHebisApi) {
  const Catalog c = task::loadBuiltinCatalog("hebi-x");
  struct Row {
    std::vector<std::string> modules;  // after the X5-9
    Eigen::Vector3d position;
    Eigen::Matrix3d rotation;
    double mass;  // everything, the X5-9 included
  };
  Eigen::Matrix3d rx_minus, rx_plus, ra_inline, inline_ra, inline_inline;
  rx_minus << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  rx_plus << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  ra_inline << 0, 0, 1, 0.6442, 0.7648, 0, -0.7648, 0.6442, 0;
  inline_ra << 0, -0.6442, -0.7648, 0, 0.7648, -0.6442, 1, 0, 0;
  inline_inline << 0.7648, -0.6442, 0, 0.6442, 0.7648, 0, 0, 0, 1;
  Eigen::Matrix3d ra_ra;
  ra_ra << 1, 0, 0, 0, 0.7648, -0.6442, 0, 0.6442, 0.7648;
  const Row rows[] = {
      {{"link"}, {0.3, -0.01288, 0.06635}, ra_ra, 0.679},
      {{"link-inline-output"}, {0.3, 0.0, 0.05105}, ra_inline, 0.692},
      {{"link-inline-input"}, {-0.0153, -0.01288, 0.33105}, inline_ra, 0.694},
      {{"link-inline"}, {0.0, 0.0, 0.33105}, inline_inline, 0.707},
      {{"X5LightLeft"}, {0, 0.043, 0.07105}, rx_minus, 0.46},
      {{"X5LightRight"}, {0, -0.043, 0.07105}, rx_plus, 0.46},
      {{"X5HeavyRightOutside"}, {0, -0.0375, 0.08605}, rx_plus, 0.575},
      {{"X5HeavyLeftInside"}, {0, -0.0225, 0.08605}, rx_minus, 0.575},
      {{"parallel-gripper"}, {0, 0, 0.12605}, Eigen::Matrix3d::Identity(), 0.6064},
  };
  for (const Row& r : rows) {
    std::vector<std::string> seq = {"X5-9"};
    seq.insert(seq.end(), r.modules.begin(), r.modules.end());
    if (seq.back() != "parallel-gripper") seq.push_back("end-effector");
    ChainOptions o;
    o.link_length = {0.3, 0.3};  // extension 0.3
    const Chain chain = buildChain(c, seq, o);
    Eigen::VectorXd d = 0.5 * (chain.designLower() + chain.designUpper());
    for (int v = 0; v < chain.numDesign(); ++v)
      if (chain.design[v].name.find("twist") != std::string::npos) d[v] = 0.7;
    kinematics::ChainWorkspace ws(chain);
    kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(1), d);
    // HEBI's custom end effector adds nothing; ours is a 0.03 m plate, 0.05 kg.
    const bool plate = seq.back() == "end-effector";
    const int before_plate = plate ? chain.toolFrame() - 1 : chain.toolFrame();
    EXPECT_LT((ws.p[before_plate] - r.position).norm(), 1e-4) << r.modules[0] << ": " << ws.p[before_plate].transpose();
    EXPECT_LT((ws.R[before_plate] - r.rotation).cwiseAbs().maxCoeff(), 1e-4) << r.modules[0];
    double mass = 0.0;
    for (const auto& b : chain.bodies) mass += b.mass + (b.mass_variable >= 0 ? b.mass_slope * d[b.mass_variable] : 0.0);
    EXPECT_NEAR(mass - (plate ? 0.05 : 0.0), r.mass, 1e-6) << r.modules[0];
  }
}

TEST(Catalogs, DhModuleIsCamposModule) {
  const Catalog c = task::loadBuiltinCatalog("dh");
  const ModuleSpec* m = c.find("dh-module");
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->offset, 0.055);
  EXPECT_DOUBLE_EQ(m->twist.min, 0.0);
  EXPECT_DOUBLE_EQ(m->twist.max, M_PI);
}

TEST(ChainBuilder, DhChainHasLengthsTwistsAndCamposPoints) {
  const Catalog c = task::loadBuiltinCatalog("dh");
  ChainOptions o;
  o.link_length = {0.0, 1.0};
  const Chain chain = buildChain(c, {"dh-module", "dh-module", "dh-module"}, o);
  EXPECT_EQ(chain.numJoints(), 3);
  ASSERT_EQ(chain.numDesign(), 5);
  EXPECT_EQ(chain.design[0].name, "link_1.length");
  EXPECT_TRUE(chain.design[0].is_length);
  EXPECT_EQ(chain.design[1].name, "link_1.twist");
  EXPECT_DOUBLE_EQ(chain.design[1].upper, M_PI);
  EXPECT_EQ(chain.design[4].name, "link_3.length");
  // Campos et al. Def. 4: 2 n_mod segments (offset, link per module).
  EXPECT_EQ(chain.segments.size(), 6u);
  EXPECT_TRUE(chain.bodies.empty());
  EXPECT_EQ(chain.joints[0].continuous_torque, 0.0);
}

TEST(ChainBuilder, FreeBaseAddsThreeDesignTranslations) {
  const Catalog c = task::loadBuiltinCatalog("hebi-x");
  ChainOptions o;
  o.base.free = true;
  o.base.region_min = Eigen::Vector3d(-0.1, -0.2, 0.0);
  o.base.region_max = Eigen::Vector3d(0.1, 0.2, 0.0);
  const Chain chain = buildChain(c, {"X5-9", "link", "X5-4", "link", "end-effector"}, o);
  ASSERT_EQ(chain.numDesign(), 7);
  EXPECT_EQ(chain.design[0].name, "base.x");
  EXPECT_EQ(chain.design[1].lower, -0.2);
  EXPECT_EQ(chain.design[3].name, "link_1.extension");
  EXPECT_EQ(chain.design[4].name, "link_1.twist");
  EXPECT_EQ(chain.joints[1].module_name, "X5-4");
  EXPECT_EQ(chain.joints[1].continuous_torque, 4.0);
}

TEST(ChainBuilder, RefusesSequencesThatCannotBeBuilt) {
  const Catalog c = task::loadBuiltinCatalog("hebi-x");
  EXPECT_THROW(buildChain(c, {"X5-9", "nope"}, {}), std::invalid_argument);
  EXPECT_THROW(buildChain(c, {"link", "end-effector"}, {}), std::invalid_argument);
  EXPECT_THROW(buildChain(c, {"X5-9", "end-effector", "link"}, {}), std::invalid_argument);
}

TEST(ChainBuilder, AJointGetsTheOverlapOfItsModulesLimitsAndTheTasks) {
  Catalog c = task::loadBuiltinCatalog("dh");
  ASSERT_FALSE(c.modules.empty());
  const Chain free_chain = buildChain(c, {"dh-module", "dh-module"}, {});
  EXPECT_EQ(free_chain.joints[0].lower, -2.0 * M_PI);
  EXPECT_EQ(free_chain.joints[0].upper, 2.0 * M_PI);
  c.modules[0].position_limits = {-2.0, 1.0};
  ChainOptions options;
  options.joint_limits = {-1.5, 3.0};
  const Chain chain = buildChain(c, {"dh-module", "dh-module"}, options);
  for (const auto& joint : chain.joints) {
    EXPECT_EQ(joint.lower, -1.5);
    EXPECT_EQ(joint.upper, 1.0);
  }
  options.joint_limits = {1.5, 3.0};
  EXPECT_THROW(buildChain(c, {"dh-module"}, options), std::invalid_argument);
}

TEST(Catalogs, ActuatorsAndDhModulesMayHavePositionLimits) {
  const Catalog c = task::readCatalog(
      "format: 1\nname: k\nmodules:\n"
      "  - {name: a, type: actuator, offset: 0.03, mass: 0.3, continuous_torque: 2, peak_torque: 4, max_speed: 3,\n"
      "     position_limits: {min: -1.5, max: 2.5}}\n"
      "  - {name: e, type: end-effector, mass: 0.1, xyz: [0, 0, 0.05]}\n",
      "k.yaml");
  EXPECT_EQ(c.find("a")->position_limits.min, -1.5);
  EXPECT_EQ(c.find("a")->position_limits.max, 2.5);
  EXPECT_FALSE(isLimited(c.find("e")->position_limits));
  const std::pair<const char*, const char*> bad[] = {
      {"{min: 1, max: -1}", "k.yaml:5:23: modules[0].position_limits: expected max - min > 0.0002 rad"},
      {"{min: -7, max: 1}", "k.yaml:5:29: modules[0].position_limits.min: expected a number from -6.28319 to 6.28319, got -7"},
      {"{min: -1}", "k.yaml:5:23: modules[0].position_limits: missing required key 'max'"},
  };
  for (const auto& [limits, message] : bad) {
    try {
      task::readCatalog(std::string("format: 1\nname: k\nmodules:\n"
                                    "  - {name: a, type: dh-module, offset: 0.05, twist: {min: 0, max: 1},\n"
                                    "     position_limits: ") +
                            limits + "}\n",
                        "k.yaml");
      ADD_FAILURE() << limits << " was accepted";
    } catch (const task::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

TEST(Catalogs, CatalogErrorsNameTheCatalogFile) {
  try {
    task::readCatalog("format: 1\nname: k\nmodules:\n  - {name: a, type: actuator, mass: 1}\n", "k.yaml");
    FAIL();
  } catch (const task::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("k.yaml:4:5: modules[0]: missing required key", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace modsynth::model
