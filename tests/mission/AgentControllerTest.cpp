#include <cov/mission/AgentController.h>
#include <cov/motion/WallGuard.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>
#include <numeric>

namespace cov {
namespace {

constexpr double kPi = 3.14159265358979323846;

AgentController constantAgent(const char* shape, double k) {
  PowerParams p;
  p.law = "constant";
  p.k = k;
  return AgentController(makeActionShape(shape), makePowerLaw(p), MotionParams{3.0, 0.2, 10.0});
}

double depositTotal(const AgentController& a) {
  const auto& v = a.deposit().increments;
  return std::accumulate(v.begin(), v.end(), 0.0);  // Σ ΔΛ·h² with h = 1
}

TEST(AgentController, DepositIsThePowerTimesTheFootprintAreaInsideOrAtTheEdge) {
  // ∫σ̃ dμ = 1 on Ω ∩ D_x, so Σ ΔΛ h² = K·gain·πR² wherever the agent is: the whole action is
  // spent on D_x, also with half the disk outside it (docs/MODEL.md §1).
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  const double expected = 500.0 * m.depositGain(0.1) * kPi * 100.0;
  for (const char* shape : {"quadratic", "disk"}) {
    AgentController a = constantAgent(shape, 500.0);
    a.decide(m, {50.0, 50.0}, std::nullopt, 0.1);
    EXPECT_NEAR(depositTotal(a), expected, 1e-9 * expected) << shape;
    a.decide(m, {0.0, 50.0}, std::nullopt, 0.1);
    EXPECT_NEAR(depositTotal(a), expected, 1e-9 * expected) << shape << " at the edge";
    a.decide(m, {0.0, 0.0}, std::nullopt, 0.1);
    EXPECT_NEAR(depositTotal(a), expected, 1e-9 * expected) << shape << " in the corner";
  }
}

TEST(AgentController, DepositIsStampedAtTheEndOfTheStep) {
  auto d = test::squareDomain(30, 30, 50.0);
  CoverageMap m = test::paperMap(d);
  m.advance(2.0);
  AgentController a = constantAgent("quadratic", 100.0);
  a.decide(m, {15.0, 15.0}, std::nullopt, 0.5);
  EXPECT_DOUBLE_EQ(a.deposit().stamp, 2.5);
}

TEST(AgentController, VariablePowerSaturatesOnAnUncoveredMapAndStopsWhenCovered) {
  auto d = test::squareDomain(40, 40, 50.0);
  CoverageMap m = test::paperMap(d);
  AgentController a(makeActionShape("quadratic"), makePowerLaw(PowerParams{}),
                    MotionParams{3.0, 0.2, 10.0});
  EXPECT_DOUBLE_EQ(a.decide(m, {20, 20}, Vec2(35, 35), 0.1).power, 3000.0);  // 300·50 > 3000
  EXPECT_DOUBLE_EQ(a.last().motion.u.norm(), 0.0);  // ς = 1: stays to cover (eq. 16)
  std::vector<double> full(d->cellCount(), 60.0);   // over-covered everywhere
  m.setValues(full, m.time());
  EXPECT_DOUBLE_EQ(a.decide(m, {20, 20}, Vec2(35, 35), 0.1).power, 0.0);
  EXPECT_NEAR(a.last().motion.u.norm(), 3.0 * std::tanh(2.0 * std::sqrt(450.0) / 10.0), 1e-12);
  EXPECT_DOUBLE_EQ(depositTotal(a), 0.0);
}

TEST(AgentController, OffTheDomainItSpendsNothingAndHeadsForItsObjective) {
  auto d = test::squareDomain(40, 40, 50.0);
  CoverageMap m = test::paperMap(d);
  AgentController a(makeActionShape("quadratic"), makePowerLaw(PowerParams{}),
                    MotionParams{3.0, 0.2, 10.0});
  const auto& dec = a.decide(m, {-50, 20}, Vec2(20, 20), 0.1);
  EXPECT_EQ(dec.footprint.cells, 0);
  EXPECT_DOUBLE_EQ(dec.power, 0.0);
  EXPECT_NEAR(dec.motion.u.x(), 3.0 * std::tanh(14.0), 1e-12);
  EXPECT_TRUE(a.deposit().empty());
}

TEST(AgentController, AUnicycleBesideADoorwayGetsThroughIt) {
  // The office's doors (docs/scenarios.md): a wall y ∈ [10, 12) across a 20 × 24 domain with a
  // door x ∈ [8, 14), the objective (3, 18) in the room above, behind the wall. The map is
  // covered (Λ = Λ*: ς = 0, W_loc = 0), so u is the global law alone, 3·tanh(2d/R) along the
  // geodesic (docs/MODEL.md §10). A unicycle (offset 0.5, ω_max 2, k = 3) starts below the
  // wall, beside the door or under its edge, facing along the wall, into it or away, and runs
  // the mission's stages: decide at z, the wall guard, drive, the exact step. The way is at most
  // about 6 + 10 + 11 = 27 units, 9 time units at k = 3: every start must reach the objective
  // (z within 1 of it) in 40 time units, the body never in the wall. (Before the guard kept
  // the controlled point's disc off the walls, most of these stalled at the door's corner,
  // facing the wall.)
  auto d = test::squareDomain(20.0, 24.0, 50.0);
  test::addWall(*d, 0, 10, 7, 11);
  test::addWall(*d, 14, 10, 19, 11);
  CoverageMap m = test::paperMap(d);
  m.setValues(std::vector<double>(d->cellCount(), 50.0), 0.0);
  const Vec2 objective(3.0, 18.0);
  const double dt = 0.1;
  for (const double r : {0.0, 0.5}) {
    // Just below the wall, as close as a start may be (r + 2ℓ, docs/MODEL.md §10).
    const double y = 10.0 - r - 1.0 - 0.05;
    for (const double x : {4.0, 7.0, 7.8, 8.3, 13.5}) {
      for (const double theta : {0.0, kPi / 2.0, kPi, -kPi / 2.0, 0.4}) {
        AgentController a(makeActionShape("quadratic"), makePowerLaw(PowerParams{}),
                          MotionParams{3.0, 0.2, 10.0}, r,
                          KinematicsParams{KinematicsParams::kUnicycle, 0.5, 2.0});
        const Vec2 start(x, y);
        Pose pose{start, theta};
        ASSERT_FALSE(overlapsObstacle(*d, start, r + 1.0));
        int n = 0;
        for (; n < 400; ++n) {
          if ((a.kinematics().controlledPoint(pose) - objective).norm() < 1.0) break;
          a.decide(m, pose, objective, dt);
          a.guardWalls(*d, pose, dt);
          const BaseCommand& c = a.drive(pose);
          pose = a.kinematics().step(pose, a.last().motion.u, c, dt);
          ASSERT_FALSE(overlapsObstacle(*d, pose.p, r))
              << "r " << r << " from " << start.transpose() << " θ " << theta << " step " << n;
        }
        EXPECT_LT(n, 400) << "r " << r << " from " << start.transpose() << " θ " << theta
                          << ": stalled at p " << pose.p.transpose() << " θ " << pose.theta;
      }
    }
  }
}

}  // namespace
}  // namespace cov
