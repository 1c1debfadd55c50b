#include <cov/motion/Kinematics.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace cov {
namespace {

KinematicsParams unicycle(double offset = 0.5, double omegaMax = 2.0) {
  KinematicsParams k;
  k.model = KinematicsParams::kUnicycle;
  k.offset = offset;
  k.omegaMax = omegaMax;
  return k;
}

// The reference: Euler's method on ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω in n substeps; its error
// is O(dt/n), ~1e-6 for n = 10^6 over the steps below.
Pose euler(Pose s, const BaseCommand& c, double dt, int n) {
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    s.p += c.v * h * Vec2(std::cos(s.theta), std::sin(s.theta));
    s.theta += c.omega * h;
  }
  s.theta = wrapAngle(s.theta);
  return s;
}

TEST(UnicycleStep, AQuarterTurnEndsOnTheArcsClosedForm) {
  // v = 1, ω = π/2 over dt = 1 from θ = 0: a quarter of the circle of radius v/ω = 2/π about
  // (0, 2/π), ending at (2/π, 2/π) heading π/2.
  const Pose s = unicycleStep(Pose{Vec2(0, 0), 0.0}, BaseCommand{1.0, kPi / 2}, 1.0);
  EXPECT_NEAR(s.p.x(), 2.0 / kPi, 1e-15);
  EXPECT_NEAR(s.p.y(), 2.0 / kPi, 1e-15);
  EXPECT_NEAR(s.theta, kPi / 2, 1e-15);
  // From (1, 2) heading π (along −x), ω = −π/2 turns clockwise towards +y: the chord
  // 2√2/π along the mid-heading 3π/4 ends at (1 − 2/π, 2 + 2/π), heading π/2.
  const Pose r = unicycleStep(Pose{Vec2(1, 2), kPi}, BaseCommand{1.0, -kPi / 2}, 1.0);
  EXPECT_NEAR(r.p.x(), 1.0 - 2.0 / kPi, 1e-15);
  EXPECT_NEAR(r.p.y(), 2.0 + 2.0 / kPi, 1e-15);
  EXPECT_NEAR(r.theta, kPi / 2, 1e-15);
}

TEST(UnicycleStep, AWholeTurnComesBackAndAHalfTurnEndsADiameterAway) {
  const Pose whole = unicycleStep(Pose{Vec2(3, 4), 0.5}, BaseCommand{2.0, 2.0 * kPi}, 1.0);
  EXPECT_NEAR(whole.p.x(), 3.0, 1e-14);
  EXPECT_NEAR(whole.p.y(), 4.0, 1e-14);
  EXPECT_NEAR(whole.theta, 0.5, 1e-14);
  // v = π, ω = π over dt = 1: radius 1, half a turn: 2 to the left of the heading (+y).
  const Pose half = unicycleStep(Pose{Vec2(0, 0), 0.0}, BaseCommand{kPi, kPi}, 1.0);
  EXPECT_NEAR(half.p.x(), 0.0, 1e-15);
  EXPECT_NEAR(half.p.y(), 2.0, 1e-15);
  EXPECT_NEAR(std::abs(half.theta), kPi, 1e-15);  // wrapped into [−π, π]
}

TEST(UnicycleStep, AgreesWithAFineEulerReference) {
  const struct {
    Pose start;
    BaseCommand c;
    double dt;
  } cases[] = {{{Vec2(0, 0), 0.0}, {1.0, kPi / 2}, 1.0},
               {{Vec2(10, -3), 2.5}, {-1.5, 0.7}, 0.8},
               {{Vec2(-4, 7), -3.0}, {3.0, -2.0}, 0.1},
               {{Vec2(1, 1), 1.0}, {0.3, 5.0}, 2.0}};
  for (const auto& k : cases) {
    const Pose exact = unicycleStep(k.start, k.c, k.dt);
    const Pose ref = euler(k.start, k.c, k.dt, 1000000);
    EXPECT_NEAR(exact.p.x(), ref.p.x(), 2e-6);
    EXPECT_NEAR(exact.p.y(), ref.p.y(), 2e-6);
    EXPECT_NEAR(exact.theta, ref.theta, 1e-9);
  }
}

TEST(UnicycleStep, TheStraightLineLimitIsContinuous) {
  const Pose start{Vec2(2, 3), 0.9};
  const Pose straight = unicycleStep(start, BaseCommand{2.0, 0.0}, 0.5);
  EXPECT_EQ(straight.p, start.p + 1.0 * Vec2(std::cos(0.9), std::sin(0.9)));
  EXPECT_EQ(straight.theta, 0.9);
  // A small turn moves the end by about v·dt²·|ω|/2 sideways, no more: no 0/0 blow-up.
  for (double w : {1e-300, 1e-12, -1e-9, 1e-6, -1e-3}) {
    const Pose s = unicycleStep(start, BaseCommand{2.0, w}, 0.5);
    EXPECT_LE((s.p - straight.p).norm(), 2.0 * 0.25 * std::abs(w) / 2 * (1 + 1e-6) + 1e-15) << w;
  }
  // Across the series' threshold (|ω·dt/2| = 1e-4) the two branches meet to rounding.
  const double w0 = 2e-4 / 0.5;
  const Pose below = unicycleStep(start, BaseCommand{2.0, std::nextafter(w0, 0.0)}, 0.5);
  const Pose above = unicycleStep(start, BaseCommand{2.0, w0}, 0.5);
  EXPECT_NEAR(below.p.x(), above.p.x(), 2e-15);
  EXPECT_NEAR(below.p.y(), above.p.y(), 2e-15);
}

TEST(UnicycleStep, SincIsOneAtZeroAndMeetsItsSeries) {
  EXPECT_EQ(sinc(0.0), 1.0);
  EXPECT_NEAR(sinc(kPi / 2), 2.0 / kPi, 1e-16);
  EXPECT_NEAR(sinc(std::nextafter(1e-4, 0.0)), std::sin(1e-4) / 1e-4, 2e-16);
  EXPECT_EQ(sinc(-0.3), sinc(0.3));
}

TEST(Kinematics, TheControlledPointLiesOffsetAheadOfTheBody) {
  const Kinematics u(unicycle(0.5), 3.0);
  const Vec2 z = u.controlledPoint(Pose{Vec2(1, 2), kPi / 2});
  EXPECT_NEAR(z.x(), 1.0, 1e-16);
  EXPECT_EQ(z.y(), 2.5);
  const Kinematics si(KinematicsParams{}, 3.0);
  EXPECT_EQ(si.controlledPoint(Pose{Vec2(1, 2), 1.0}), Vec2(1, 2));
}

TEST(Kinematics, TheDiffeomorphismsInverseGivesUBackAtZ) {
  const Kinematics k(unicycle(0.5, 2.0), 3.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), len(0.0, 0.9);
  for (int i = 0; i < 1000; ++i) {
    const double theta = angle(rng);
    // |u| < 0.9 keeps |v| ≤ 0.9 < 3 and |ω| ≤ 0.9/0.5 = 1.8 < 2: unsaturated.
    const Vec2 u = len(rng) * Vec2(std::cos(angle(rng)), std::sin(angle(rng))).normalized();
    const BaseCommand c = k.command(u, theta);
    const Vec2 back = k.velocityAt(c, theta);
    ASSERT_NEAR(back.x(), u.x(), 1e-15) << i;
    ASSERT_NEAR(back.y(), u.y(), 1e-15) << i;
  }
  // By hand: heading 0, u = (1, 0.5): v = 1, ω = 0.5/0.5 = 1.
  const BaseCommand c = k.command(Vec2(1, 0.5), 0.0);
  EXPECT_EQ(c.v, 1.0);
  EXPECT_EQ(c.omega, 1.0);
}

TEST(Kinematics, SaturationScalesBothByOneFactorAndKeepsTheDirectionOfU) {
  const Kinematics k(unicycle(0.5, 2.0), 3.0);
  // Heading 0, u = (0, 3) straight to the left: v = 0, ω = 3/0.5 = 6 → 2; ż = ℓω = 1 along u.
  const BaseCommand side = k.command(Vec2(0, 3), 0.0);
  EXPECT_EQ(side.v, 0.0);
  EXPECT_EQ(side.omega, 2.0);
  // u = (2, 2) at heading 0: v = 2, ω = 4 → factor 2: v = 1, ω = 2; ż = (1, 1), along u.
  const BaseCommand diag = k.command(Vec2(2, 2), 0.0);
  EXPECT_EQ(diag.v, 1.0);
  EXPECT_EQ(diag.omega, 2.0);
  EXPECT_EQ(k.velocityAt(diag, 0.0), Vec2(1, 1));
  // A slow turn with a low speed limit: v = 3 → 1 (max_speed 1), ω = 1 → 1/3.
  const Kinematics slow(unicycle(0.5, 2.0), 1.0);
  const BaseCommand fwd = slow.command(Vec2(3, 0.5), 0.0);
  EXPECT_EQ(fwd.v, 1.0);
  EXPECT_NEAR(fwd.omega, 1.0 / 3.0, 1e-16);
  // Backwards: u behind the heading drives the base in reverse (v < 0), z still moves along u.
  const BaseCommand back = k.command(Vec2(-1, 0), 0.0);
  EXPECT_EQ(back.v, -1.0);
  EXPECT_EQ(back.omega, 0.0);
}

TEST(Kinematics, BoundedLeavesACommandWithinTheLimitsAsItIsAndScalesOneBeyond) {
  const Kinematics k(unicycle(0.5, 2.0), 3.0);
  const BaseCommand in{3.0 * (1 + 1e-12), -2.0};
  EXPECT_EQ(k.bounded(in).v, in.v);
  EXPECT_EQ(k.bounded(in).omega, in.omega);
  const BaseCommand over = k.bounded(BaseCommand{6.0, 2.0});
  EXPECT_EQ(over.v, 3.0);
  EXPECT_EQ(over.omega, 1.0);
  const BaseCommand spin = k.bounded(BaseCommand{0.0, -8.0});
  EXPECT_EQ(spin.v, 0.0);
  EXPECT_EQ(spin.omega, -2.0);
  const Kinematics si(KinematicsParams{}, 3.0);
  EXPECT_NEAR(si.bounded(Vec2(3, 4)).x(), 1.8, 1e-15);  // |u| = 5 → 3
  EXPECT_NEAR(si.bounded(Vec2(3, 4)).y(), 2.4, 1e-15);
  EXPECT_EQ(si.bounded(Vec2(1, 2)), Vec2(1, 2));
  // A base whose speed limit is 0 does not move.
  const Kinematics still(unicycle(), 0.0);
  EXPECT_EQ(still.bounded(BaseCommand{1.0, 0.0}).v, 0.0);
  EXPECT_EQ(still.command(Vec2(1, 0), 0.0).v, 0.0);
}

TEST(Kinematics, TheSingleIntegratorIsThePapersStep) {
  const Kinematics si(KinematicsParams{}, 3.0);
  const Vec2 u(1.5, -2.0);
  const BaseCommand c = si.command(u, 0.7);
  EXPECT_EQ(c.v, 2.5);
  EXPECT_EQ(c.omega, 0.0);
  const Pose s = si.step(Pose{Vec2(10, 20), 0.0}, u, c, 0.1);
  EXPECT_EQ(s.p, Vec2(10, 20) + u * 0.1);
  EXPECT_EQ(s.theta, 0.0);
  EXPECT_EQ(si.distance(u, c, 0.1), u.norm() * 0.1);
  // The unicycle's distance is the arc's length |v|·dt, also when reversing.
  const Kinematics un(unicycle(), 3.0);
  EXPECT_EQ(un.distance(u, BaseCommand{-2.0, 1.0}, 0.5), 1.0);
}

TEST(Kinematics, BadParametersAreRefused) {
  EXPECT_THROW(Kinematics(unicycle(0.0), 3.0), std::invalid_argument);
  EXPECT_THROW(Kinematics(unicycle(0.5, 0.0), 3.0), std::invalid_argument);
  EXPECT_THROW(Kinematics(unicycle(), -1.0), std::invalid_argument);
  KinematicsParams bad;
  bad.model = "tracked";
  EXPECT_THROW(Kinematics(bad, 3.0), std::invalid_argument);
  KinematicsParams si;  // the unicycle's parameters do not matter to a single integrator
  si.offset = 0.0;
  EXPECT_NO_THROW(Kinematics(si, 3.0));
}

}  // namespace
}  // namespace cov
