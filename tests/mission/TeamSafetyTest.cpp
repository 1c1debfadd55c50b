#include <cov/mission/Mission.h>
#include <cov/mission/TeamSafety.h>
#include <gtest/gtest.h>
#include <helpers/Scenarios.h>

#include <cmath>

namespace cov {
namespace {

/// Two agents of one class at explicit starts, [safety] min_separation = 2.5.
Scenario pair(bool unicycle, double across) {
  Scenario sc = test::paperScenario(50.0, 30.0);
  sc.classes[0].count = 2;
  sc.classes[0].starts = {Vec2(40, 50), Vec2(60, 50 + across)};
  sc.classes[0].bodyRadius = 1.0;
  if (unicycle) sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;  // ℓ 0.5, ω 2
  sc.safety.minSeparation = 2.5;
  return sc;
}

TEST(TeamSafety, TheUnicyclesRealisableSetIsItsSaturationBox) {
  // ℓ = 0.5, ω_max = 2, k = 3, heading π/2: |u.y| ≤ 3 along the heading, |u.x| ≤ ℓ·ω_max = 1
  // across it; the step error |u|·ω_max·dt²/2 with |u| ≤ √(3² + 1²).
  const TeamSafety ts(pair(true, 0.0));
  const ControlSet set = ts.controlSet(0, M_PI / 2, 0.1);
  EXPECT_EQ(set.sideCount, 4);
  EXPECT_FALSE(std::isfinite(set.maxSpeed));
  const auto corner = nearestFeasible(Vec2(5, 5), set.sides.data(), 4, set.maxSpeed);
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->x(), 1.0, 1e-12);
  EXPECT_NEAR(corner->y(), 3.0, 1e-12);
  EXPECT_NEAR(set.stepError, std::sqrt(10.0) * 2.0 * 0.01 / 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(ts.bodies()[0].offset, 0.5);
  EXPECT_DOUBLE_EQ(ts.bodies()[0].maxSpeed, std::sqrt(10.0));
  // The single integrator's: the disk |u| ≤ k, no step error, no offset.
  const TeamSafety si(pair(false, 0.0));
  EXPECT_EQ(si.controlSet(0, 0.0, 0.1).sideCount, 0);
  EXPECT_EQ(si.controlSet(0, 0.0, 0.1).maxSpeed, 3.0);
  EXPECT_EQ(si.controlSet(0, 0.0, 0.1).stepError, 0.0);
  EXPECT_EQ(si.bodies()[1].offset, 0.0);
}

TEST(TeamSafety, TwoUnicyclesDrivenHeadOnNeverComeCloserThanDMin) {
  // Two unicycles facing each other, their controlled points driven at speed 3 straight at
  // each other (then 0.3 off the line), filtered, turned into (v, ω) and moved by the exact
  // step: their axles never come closer than d_min = 2.5. Without the filter they meet.
  for (const double across : {0.0, 0.3}) {
    SCOPED_TRACE(across);
    for (const bool filtered : {true, false}) {
      const Scenario sc = pair(true, across);
      TeamSafety ts(sc);
      const Kinematics k(sc.classes[0].kinematics, 3.0);
      std::vector<Pose> poses{{sc.classes[0].starts[0], 0.0}, {sc.classes[0].starts[1], M_PI}};
      double closest = std::numeric_limits<double>::infinity();
      int active = 0;
      for (int step = 0; step < 300; ++step) {
        const Vec2 goal[2] = {Vec2(100, 50), Vec2(0, 50)};
        for (std::size_t i = 0; i < 2; ++i) ts.see(i, k.controlledPoint(poses[i]));
        std::vector<Pose> next = poses;
        for (std::size_t i = 0; i < 2; ++i) {
          const Vec2 z = k.controlledPoint(poses[i]);
          Vec2 u = 3.0 * (goal[i] - z).normalized();
          if (filtered) {
            const SafetyResult& r = ts.filter(i, u, k, poses[i].theta, 0.1);
            active += r.active ? 1 : 0;
            u = r.u;
          }
          const BaseCommand c = k.command(u, poses[i].theta);
          next[i] = k.step(poses[i], u, c, 0.1);
        }
        poses = next;
        closest = std::min(closest, closestPair(poses));
      }
      if (filtered) {
        EXPECT_GE(closest, 2.5);
        EXPECT_GT(active, 0);
      } else {
        EXPECT_LT(closest, 2.5);
      }
    }
  }
}

TEST(TeamSafety, AUnicycleCrowdInAMissionNeverComesCloserThanDMin) {
  Scenario sc = test::paperScenario(50.0, 60.0);
  sc.geometry.xMax = sc.geometry.yMax = 50.0;
  sc.classes[0].count = 20;
  sc.classes[0].bodyRadius = 1.0;
  sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;
  sc.safety.minSeparation = 2.5;
  Mission m(sc, {7, std::nullopt});
  // Starts at least d_min + 2·(ℓ + ℓ) = 4.5 apart, so that the controlled points start
  // d_min + ℓ + ℓ apart whatever the headings.
  EXPECT_GE(m.minSeparation(), 4.5);
  m.run();
  EXPECT_GE(m.minSeparation(), 2.5);
  EXPECT_GT(m.avoidanceActiveSteps(), 0);
  sc.safety.minSeparation = 0.0;
  Mission off(sc, {7, std::nullopt});
  off.run();
  EXPECT_LT(off.minSeparation(), 2.5);
}

}  // namespace
}  // namespace cov
