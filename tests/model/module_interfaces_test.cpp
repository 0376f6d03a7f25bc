// HRDF's interface rule on the shipped hebi-x catalog: the pairs HEBI's own kits use fit,
// the ones the hardware cannot mount do not.
#include "modsynth/model/module_interfaces.hpp"

#include <gtest/gtest.h>

#include "modsynth/task/catalog_reader.hpp"

namespace modsynth::model {
namespace {

TEST(ModuleInterfaces, HebiKitsMountAndMisfitsAreNamed) {
  const Catalog cat = task::loadBuiltinCatalog("hebi-x");
  const auto fits = [&](const char* a, const char* b) { return fitsAfter(*cat.find(a), *cat.find(b)); };
  EXPECT_TRUE(fits("X5-9", "link"));           // actuator output (A) into a link's input (B)
  EXPECT_TRUE(fits("link", "X8-3"));           // a link's output into an actuator housing
  EXPECT_TRUE(fits("X5-4", "X5LightLeft"));    // brackets mount like links
  EXPECT_TRUE(fits("X5-4", "parallel-gripper"));
  EXPECT_TRUE(fits("link", "end-effector"));   // a custom end effector fits anything
  EXPECT_FALSE(fits("X5-9", "X5-4"));          // output into output type: no
  EXPECT_FALSE(fits("link", "link"));          // two links: same polarity
  EXPECT_FALSE(fits("end-effector", "link"));  // nothing follows an end effector

  EXPECT_FALSE(firstMisfit(cat, {"X5-9", "link", "X5-4", "link", "end-effector"}).has_value());
  const auto misfit = firstMisfit(cat, {"X5-9", "link", "X5-4", "X5-1"});
  ASSERT_TRUE(misfit.has_value());
  EXPECT_EQ(misfit->index, 3);
  EXPECT_NE(misfit->why.find("'X5-1' (input X-AH-A) does not mount on 'X5-4' (output X-AO-A)"), std::string::npos)
      << misfit->why;
}

TEST(ModuleInterfaces, ModulesWithoutInterfacesFitAnything) {
  const Catalog dh = task::loadBuiltinCatalog("dh");
  EXPECT_FALSE(firstMisfit(dh, {"dh-module", "dh-module", "dh-module"}).has_value());
}

}  // namespace
}  // namespace modsynth::model
