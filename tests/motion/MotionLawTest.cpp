#include <cov/motion/MotionLaw.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cov {
namespace {

MotionLaw paperLaw() { return MotionLaw(MotionParams{3.0, 0.2, 10.0}); }

FootprintIntegrals integrals(double varsigma, Vec2 gradient) {
  FootprintIntegrals f;
  f.varsigma = varsigma;
  f.gradient = gradient;
  f.cells = 316;
  return f;
}

TEST(MotionLaw, FullyUncoveredNeighbourhoodStopsTheAgentUnderTheLocalLaw) {
  const auto c = paperLaw().command(integrals(1.0, {0.0, 0.0}), {50, 50}, Vec2(90, 90));
  EXPECT_DOUBLE_EQ(c.wLoc, 1.0);
  EXPECT_DOUBLE_EQ(c.wGlo, 0.0);
  EXPECT_DOUBLE_EQ(c.u.norm(), 0.0);  // eq. (16): (1 − ς⁺) = 0
}

TEST(MotionLaw, CoveredNeighbourhoodGoesToTheObjectiveAtFullSpeed) {
  const auto c = paperLaw().command(integrals(-0.3, {1.0, 0.0}), {0, 0}, Vec2(30, 40));
  EXPECT_DOUBLE_EQ(c.wLoc, 0.0);
  EXPECT_DOUBLE_EQ(c.wGlo, 1.0);
  const double kg = std::tanh(2.0 * 50.0 / 10.0);  // eq. (10), d = 50
  EXPECT_NEAR(c.u.x(), 3.0 * kg * 0.6, 1e-12);     // toward the objective (docs/MODEL.md §3)
  EXPECT_NEAR(c.u.y(), 3.0 * kg * 0.8, 1e-12);
}

TEST(MotionLaw, BlendsBothLawsByTheLocalError) {
  const auto c = paperLaw().command(integrals(0.5, {2.0, 0.0}), {0, 0}, Vec2(0, -10));
  const double wl = std::pow(0.5, 0.2);  // eq. (13): 0.870551
  EXPECT_NEAR(c.wLoc, wl, 1e-12);
  EXPECT_NEAR(c.wGlo, 1.0 - wl, 1e-12);
  EXPECT_NEAR(c.uLocHat.x(), 1.0, 1e-12);  // eq. (9): the unit gradient
  EXPECT_NEAR(c.uGlo.y(), -std::tanh(2.0), 1e-12);
  EXPECT_NEAR(c.u.x(), 3.0 * 0.5 * wl, 1e-12);                            // 1.305826
  EXPECT_NEAR(c.u.y(), -3.0 * 0.5 * (1.0 - wl) * std::tanh(2.0), 1e-12);  // −0.187189
}

TEST(MotionLaw, GlobalGainFallsToZeroAtTheObjective) {
  const MotionLaw law = paperLaw();
  const auto at = law.command(integrals(0.0, {0, 0}), {5, 5}, Vec2(5, 5));
  EXPECT_DOUBLE_EQ(at.u.norm(), 0.0);
  const auto near = law.command(integrals(0.0, {0, 0}), {5, 5}, Vec2(6, 5));
  EXPECT_NEAR(near.u.norm(), 3.0 * std::tanh(0.2), 1e-12);
  const auto none = law.command(integrals(0.0, {0, 0}), {5, 5}, std::nullopt);
  EXPECT_DOUBLE_EQ(none.u.norm(), 0.0);
}

TEST(MotionLaw, SpeedNeverExceedsTheMotionGain) {
  const MotionLaw law = paperLaw();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0), s(-2.0, 1.5);
  for (int k = 0; k < 10000; ++k) {
    const auto c =
        law.command(integrals(s(rng), {u(rng), u(rng)}), {u(rng), u(rng)}, Vec2(u(rng), u(rng)));
    ASSERT_LE(c.u.norm(), 3.0 + 1e-12);
  }
}

TEST(MotionLaw, RejectsBadParameters) {
  EXPECT_THROW(MotionLaw(MotionParams{-1.0, 0.2, 10.0}), std::invalid_argument);
  EXPECT_THROW(MotionLaw(MotionParams{3.0, 0.0, 10.0}), std::invalid_argument);
  EXPECT_THROW(MotionLaw(MotionParams{3.0, 0.2, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace cov
