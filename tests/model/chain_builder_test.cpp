// Catalog contents and the chains they compile to.
#include "modsynth/model/chain_builder.hpp"

#include <gtest/gtest.h>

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
    EXPECT_DOUBLE_EQ(m->offset, r.name[1] == '5' ? 0.031 : 0.045) << r.name;
  }
  ASSERT_NE(c.find("link"), nullptr);
  ASSERT_NE(c.find("end-effector"), nullptr);
  EXPECT_DOUBLE_EQ(c.find("light-bracket")->mass, 0.100);
  EXPECT_DOUBLE_EQ(c.find("heavy-bracket")->mass, 0.215);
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
