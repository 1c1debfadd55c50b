#include <cov/mission/AgentController.h>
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

}  // namespace
}  // namespace cov
