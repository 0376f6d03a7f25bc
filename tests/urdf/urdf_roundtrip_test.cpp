// The written URDF, read back with urdfdom, against the chain it came from: tool pose,
// link masses, inertias and static torques agree at random configurations; every
// module is drawn; the joint limits are the catalog's.
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "modsynth/urdf/urdf_model.hpp"
#include "modsynth/urdf/urdf_writer.hpp"
#include "modsynth/kinematics/statics.hpp"
#include "test_support.hpp"

namespace modsynth::urdf {
namespace {

// Gravity torques from the URDF's links, summed here: an independent path from the
// file to the torques (no chain, no workspace).
Eigen::VectorXd urdfGravity(const UrdfModel& m, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const auto poses = m.linkPoses(q);
  Eigen::VectorXd tau(m.numRevolute());
  int qi = 0;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (!m.joints[j].revolute) continue;
    const Eigen::Vector3d axis = poses[j + 1].linear() * m.joints[j].axis, o = poses[j + 1].translation();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t l = j + 1; l < m.links.size(); ++l) moment += m.links[l].mass * (poses[l] * m.links[l].com - o);
    tau[qi++] = axis.cross(moment).dot(-g);
  }
  return tau;
}

TEST(UrdfRoundTrip, ToolPoseMassesAndTorquesMatchTheChain) {
  std::mt19937 rng(21);
  for (int joints = 2; joints <= 6; ++joints) {
    auto arm = testing::randomHebiArm(rng, joints);
    // The URDF carries no payload (a checker adds the task's); compare without it.
    for (auto& b : arm.chain.bodies)
      if (b.is_payload) b.mass = 0.0;
    const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, {}));
    ASSERT_EQ(m.numRevolute(), joints);
    const int tip = m.linkIndex("end_effector");
    ASSERT_GE(tip, 0);
    double chain_mass = 0.0, urdf_mass = 0.0;
    for (const auto& b : arm.chain.bodies) chain_mass += b.mass + (b.mass_variable >= 0 ? b.mass_slope * arm.d[b.mass_variable] : 0.0);
    for (const auto& l : m.links) urdf_mass += l.mass;
    EXPECT_NEAR(urdf_mass, chain_mass, 1e-5);
    kinematics::ChainWorkspace ws(arm.chain);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = testing::uniformIn(rng, Eigen::VectorXd::Constant(joints, -3), Eigen::VectorXd::Constant(joints, 3));
      kinematics::forwardKinematics(arm.chain, ws, q, arm.d);
      kinematics::gravityTorques(arm.chain, ws, Eigen::Vector3d(0, 0, -9.81), false);
      const Eigen::Isometry3d tool = m.linkPoses(q)[tip];
      // urdfdom writes 6 significant digits: agreement to about 1e-5.
      EXPECT_TRUE(testing::compareMatrices(tool.translation(), ws.p[arm.chain.toolFrame()], 2e-5));
      EXPECT_TRUE(testing::compareMatrices(tool.linear(), ws.R[arm.chain.toolFrame()], 2e-5));
      EXPECT_TRUE(testing::compareMatrices(urdfGravity(m, q, Eigen::Vector3d(0, 0, -9.81)), ws.tau, 1e-4));
    }
  }
}

TEST(UrdfRoundTrip, EverySegmentBecomesACylinderOfRadiusClearance) {
  std::mt19937 rng(22);
  const auto arm = testing::randomDhArm(rng, 3);
  UrdfOptions o;
  o.clearance = 0.03;
  const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, o));
  std::size_t cylinders = 0;
  for (const auto& l : m.links)
    for (const auto& c : l.cylinders) {
      ++cylinders;
      EXPECT_DOUBLE_EQ(c.radius, 0.03);
    }
  EXPECT_EQ(cylinders, arm.chain.segments.size());  // random lengths are never zero
}

// The inertia of the whole arm about the world origin, from the URDF's links.
Eigen::Matrix3d urdfInertiaAboutOrigin(const UrdfModel& m, const Eigen::VectorXd& q) {
  const auto poses = m.linkPoses(q);
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const Eigen::Matrix3d R = poses[l].linear();
    const Eigen::Vector3d c = poses[l] * m.links[l].com;
    I += R * m.links[l].inertia * R.transpose() +
         m.links[l].mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  return I;
}

// The same from the chain: each body's own inertia moved to the origin, and each
// tube's mass spread over its cylinder by a midpoint rule (not the closed form the
// writer uses).
Eigen::Matrix3d chainInertiaAboutOrigin(const model::Chain& chain, const Eigen::VectorXd& d, const Eigen::VectorXd& q) {
  kinematics::ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, q, d);
  auto point = [](double m, const Eigen::Vector3d& c) -> Eigen::Matrix3d {
    return m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  };
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  std::vector<double> tube_mass(chain.shapes.size(), 0.0);
  for (const auto& b : chain.bodies) {  // the payload too: the URDF's payload link
    const double m = b.mass + (b.mass_variable >= 0 ? b.mass_slope * d[b.mass_variable] : 0.0);
    if (b.shape >= 0) {
      tube_mass[b.shape] += m;
      continue;
    }
    const Eigen::Matrix3d& R = ws.R[b.frame];
    I += R * b.inertia * R.transpose() + point(m, ws.p[b.frame] + R * b.com);
  }
  for (std::size_t s = 0; s < chain.shapes.size(); ++s) {
    if (tube_mass[s] <= 0.0) continue;
    const model::Shape& sh = chain.shapes[s];
    const Eigen::Vector3d a = ws.p[sh.frame], c = ws.p[sh.to];
    const Eigen::Vector3d u = (c - a).normalized();
    const Eigen::Vector3d v = u.unitOrthogonal(), w = u.cross(v);
    const int na = 100, nr = 12, nt = 24;
    double total = 0.0;
    Eigen::Matrix3d Is = Eigen::Matrix3d::Zero();
    for (int i = 0; i < na; ++i)
      for (int k = 0; k < nr; ++k)
        for (int t = 0; t < nt; ++t) {
          const double r = sh.radius * (k + 0.5) / nr, th = 2.0 * M_PI * (t + 0.5) / nt;
          const Eigen::Vector3d p = a + (c - a) * (i + 0.5) / na + r * (std::cos(th) * v + std::sin(th) * w);
          Is += point(r, p);  // area element r dr dtheta
          total += r;
        }
    I += Is * (tube_mass[s] / total);
  }
  return I;
}

TEST(UrdfInertia, ALinkTubeIsASolidCylinder) {
  const model::Catalog cat = task::loadBuiltinCatalog("hebi-x");
  model::ChainOptions o;
  o.link_length = {0.05, 0.6};
  const model::Chain chain = model::buildChain(cat, {"X5-9", "link"}, o);
  Eigen::VectorXd d(2);
  d << 0.3, 0.4;  // extension, twist
  const UrdfModel m = readUrdf(urdfText(chain, d, {}));
  const UrdfLink& link = m.links[m.linkIndex("link_1")];
  const double mass = 0.199 + 0.4 * 0.3, r = 0.016, L = 0.3;
  EXPECT_NEAR(link.mass, mass, 1e-6);
  EXPECT_TRUE(testing::compareMatrices(link.com, Eigen::Vector3d(0.15, 0.0, 0.02), 1e-6));
  const double axial = 0.5 * mass * r * r, across = mass * (3 * r * r + L * L) / 12.0;
  const Eigen::Matrix3d expected = Eigen::Vector3d(axial, across, across).asDiagonal();  // the tube runs along x
  EXPECT_TRUE(testing::compareMatrices(link.inertia, expected, 1e-8));
}

TEST(UrdfInertia, TheWholeArmMatchesItsPartsAboutTheOrigin) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    const auto arm = testing::randomHebiArm(rng, 2 + trial % 4);
    const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, {}));
    const Eigen::Matrix3d expected = chainInertiaAboutOrigin(arm.chain, arm.d, arm.q);
    // urdfdom's 6 significant digits and the midpoint rule: agreement to about 1e-4.
    EXPECT_TRUE(testing::compareMatrices(urdfInertiaAboutOrigin(m, arm.q), expected, 1e-4 * expected.norm()))
        << "trial " << trial;
  }
}

TEST(UrdfVisuals, EveryModuleIsDrawn) {
  std::mt19937 rng(24);
  for (int trial = 0; trial < 8; ++trial) {
    const auto arm = trial % 2 ? testing::randomHebiArm(rng, 2 + trial % 5) : testing::randomDhArm(rng, 2 + trial % 5);
    const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, {}));
    std::set<std::string> modules_drawn;
    for (const auto& l : m.links)
      for (const auto& v : l.visuals) {
        ASSERT_EQ(v.name.rfind("module_", 0), 0u) << v.name;
        modules_drawn.insert(v.name.substr(0, v.name.find('_', 7)));
        const bool solid = v.kind == UrdfVisual::Kind::Box ? v.size.minCoeff() > 0
                                                           : v.kind == UrdfVisual::Kind::Cylinder && v.radius > 0 && v.length > 0;
        EXPECT_TRUE(solid) << v.name;
      }
    EXPECT_EQ(modules_drawn.size(), arm.chain.modules.size()) << "trial " << trial;
  }
}

TEST(UrdfLimits, EffortIsTheContinuousTorqueAndVelocityTheSpeed) {
  const model::Catalog hebi = task::loadBuiltinCatalog("hebi-x");
  const model::Chain chain = model::buildChain(hebi, {"X8-16", "link", "X5-4", "end-effector"}, {});
  const UrdfModel m = readUrdf(urdfText(chain, chain.designLower(), {}));
  ASSERT_EQ(m.numRevolute(), 2);
  EXPECT_DOUBLE_EQ(m.joints[0].effort, 16.0);
  EXPECT_DOUBLE_EQ(m.joints[0].velocity, 1.571);
  EXPECT_DOUBLE_EQ(m.joints[1].effort, 4.0);
  EXPECT_DOUBLE_EQ(m.joints[1].velocity, 3.351);
  // dh modules have nominal limits (an X5-9's peak torque and speed).
  std::mt19937 rng(25);
  const auto dh = testing::randomDhArm(rng, 3);
  const UrdfModel md = readUrdf(urdfText(dh.chain, dh.d, {}));
  for (const auto& j : md.joints)
    if (j.revolute) {
      EXPECT_DOUBLE_EQ(j.effort, 13.0);
      EXPECT_DOUBLE_EQ(j.velocity, 1.466);
    }
}

}  // namespace
}  // namespace modsynth::urdf
