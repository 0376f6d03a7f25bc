// Load limits (Romiti et al.'s load capacity): the mass a module carries against the
// module masses summed by hand, its gradient against a central difference, the least
// load over the design bounds, and where the limits come from.
#include "modsynth/model/carried_mass.hpp"

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::model {
namespace {

const std::vector<std::string> kArm = {"X8-9", "link", "X5-9", "link", "X5-4", "link", "end-effector"};

// The design vector with every link's extension set: the twists stay at their lower bound.
Eigen::VectorXd withExtensions(const Chain& chain, const std::vector<double>& extensions) {
  Eigen::VectorXd d = chain.designLower();
  for (int i = 0, k = 0; i < chain.numDesign(); ++i)
    if (chain.design[i].name.find(".extension") != std::string::npos) d[i] = extensions.at(k++);
  return d;
}

TEST(CarriedMass, IsEveryLaterModuleAndThePayload) {
  const Catalog c = task::loadBuiltinCatalog("hebi-x");
  ChainOptions o;
  o.payload = 0.25;
  const Chain chain = buildChain(c, kArm, o);
  const std::vector<double> ext = {0.3, 0.2, 0.1};
  const Eigen::VectorXd d = withExtensions(chain, ext);
  // By hand from the catalog: link mass = mass_base + mass_per_length * extension.
  const ModuleSpec& link = *c.find("link");
  auto linkMass = [&](double e) { return link.mass_base + link.mass_per_length * (e + link.mass_length_offset); };
  const double ee = c.find("end-effector")->mass, x59 = c.find("X5-9")->mass, x54 = c.find("X5-4")->mass;
  const double after_tool_link = ee + 0.25;
  EXPECT_NEAR(carriedMass(chain, 6, d), 0.25, 1e-12);  // the tool carries the payload
  EXPECT_NEAR(carriedMass(chain, 5, d), after_tool_link, 1e-12);
  EXPECT_NEAR(carriedMass(chain, 4, d), linkMass(0.1) + after_tool_link, 1e-12);
  EXPECT_NEAR(carriedMass(chain, 2, d), linkMass(0.2) + x54 + linkMass(0.1) + after_tool_link, 1e-12);
  EXPECT_NEAR(carriedMass(chain, 0, d), linkMass(0.3) + x59 + linkMass(0.2) + x54 + linkMass(0.1) + after_tool_link,
              1e-12);
}

TEST(CarriedMass, GradientMatchesACentralDifference) {
  const Chain chain = buildChain(task::loadBuiltinCatalog("hebi-x"), kArm, {});
  const Eigen::VectorXd d = withExtensions(chain, {0.31, 0.17, 0.42});
  for (int module = 0; module < static_cast<int>(kArm.size()); ++module) {
    const Eigen::RowVectorXd g = carriedMassGradient(chain, module);
    for (int i = 0; i < chain.numDesign(); ++i) {
      Eigen::VectorXd a = d, b = d;
      a[i] -= 1e-6;
      b[i] += 1e-6;
      const double fd = (carriedMass(chain, module, b) - carriedMass(chain, module, a)) / 2e-6;
      EXPECT_NEAR(g[i], fd, 1e-8) << "module " << module << ", " << chain.design[i].name;
    }
  }
  // Only the links after a module weigh on it: module 2 (X5-9) carries links 2 and 3.
  const Eigen::RowVectorXd g = carriedMassGradient(chain, 2);
  EXPECT_EQ(g[1], 0.0);  // link_1.extension is variable 0, its twist 1
  EXPECT_GT(g[2], 0.0);
}

TEST(CarriedMass, TheLeastLoadIsAtTheShortestLinks) {
  ChainOptions o;
  o.link_length = {0.05, 0.4};
  const Chain chain = buildChain(task::loadBuiltinCatalog("hebi-x"), kArm, o);
  EXPECT_NEAR(leastCarriedMass(chain, 0), carriedMass(chain, 0, withExtensions(chain, {0.05, 0.05, 0.05})), 1e-12);
  EXPECT_EQ(unmeetableLoad(chain), nullptr);  // no limits
}

TEST(CarriedMass, LimitsComeFromTheCatalogAndTheTaskTheLowerHolds) {
  Catalog c = task::loadBuiltinCatalog("hebi-x");
  for (auto& m : c.modules)
    if (m.name == "X5-9") m.max_carried_mass = 1.0;
  ChainOptions o;
  o.link_length = {0.05, 0.4};
  o.max_carried_mass = {{"X5-4", 0.4}, {"X5-9", 2.0}};
  const Chain chain = buildChain(c, kArm, o);
  ASSERT_EQ(chain.carried_limits.size(), 2u);
  EXPECT_EQ(chain.carried_limits[0].module, 2);
  EXPECT_EQ(chain.carried_limits[0].max_mass, 1.0);  // the catalog's, lower than the task's
  EXPECT_EQ(chain.carried_limits[1].module, 4);
  EXPECT_EQ(chain.carried_limits[1].max_mass, 0.4);
  EXPECT_EQ(unmeetableLoad(chain), nullptr);  // at the shortest link X5-4 carries 0.269 kg
  o.max_carried_mass["X5-4"] = 0.25;
  const Chain heavy = buildChain(c, kArm, o);
  ASSERT_NE(unmeetableLoad(heavy), nullptr);
  EXPECT_EQ(unmeetableLoad(heavy)->module, 4);
}

TEST(CarriedMass, ACatalogGivesLimitsToModulesWithMassOnly) {
  const Catalog c = task::readCatalog(
      "format: 1\nname: k\nmodules:\n"
      "  - {name: a, type: actuator, offset: 0.03, mass: 0.3, continuous_torque: 2, peak_torque: 4, max_speed: 3,\n"
      "     max_carried_mass: 1.5}\n"
      "  - {name: e, type: end-effector, mass: 0.1, xyz: [0, 0, 0.05]}\n",
      "k.yaml");
  EXPECT_EQ(c.find("a")->max_carried_mass, 1.5);
  EXPECT_FALSE(std::isfinite(c.find("e")->max_carried_mass));
  const std::pair<const char*, const char*> bad[] = {
      {"  - {name: d, type: dh-module, offset: 0.05, twist: {min: 0, max: 1}, max_carried_mass: 1}\n",
       "k.yaml:4:71: modules[0].max_carried_mass: unknown key"},
      {"  - {name: e, type: end-effector, mass: 0.1, xyz: [0, 0, 0.05], max_carried_mass: -1}\n",
       "k.yaml:4:83: modules[0].max_carried_mass: expected a number from 0 to 10000, got -1"},
  };
  for (const auto& [module, message] : bad) {
    try {
      task::readCatalog(std::string("format: 1\nname: k\nmodules:\n") + module, "k.yaml");
      ADD_FAILURE() << module << " was accepted";
    } catch (const task::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace modsynth::model
