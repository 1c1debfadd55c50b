#include <cov/mission/Mission.h>
#include <cov/mission/Team.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>
#include <helpers/Scenarios.h>

#include <cmath>
#include <limits>

namespace cov {
namespace {

// Mean of a member over the samples with time in [t0, t1].
template <class F>
double meanOver(const std::vector<MetricsSample>& s, double t0, double t1, F f) {
  double sum = 0.0;
  int n = 0;
  for (const auto& x : s)
    if (x.time >= t0 && x.time <= t1) {
      sum += f(x);
      ++n;
    }
  return n ? sum / n : std::nan("");
}

TEST(Mission, ShortPaperRunReducesTheErrorAndLeavesSaturation) {
  Mission m(test::paperScenario(50.0, 300.0), Mission::Options{7, std::nullopt});
  m.run();
  const auto& s = m.metrics().samples();
  ASSERT_EQ(s.size(), 3001u);
  EXPECT_NEAR(m.time(), 300.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.front().rmsError, 50.0);  // uncovered: ê = Λ*
  EXPECT_DOUBLE_EQ(s[1].meanPower, 3000.0);    // every agent starts saturated (I = B·Λ*)
  const double late = meanOver(s, 200.0, 300.0, [](auto& x) { return x.rmsError; });
  EXPECT_LT(late, 20.0);  // from 50 down toward the steady ≈ 10 of docs/MODEL.md §7
  const double power = meanOver(s, 200.0, 300.0, [](auto& x) { return x.meanPower; });
  EXPECT_LT(power, 2000.0);  // the variable law has left saturation
  EXPECT_GT(power, 100.0);
  EXPECT_LT(s.back().meanError, s.front().meanError);
  for (double pl : m.pathLengths()) EXPECT_GT(pl, 0.0);
  for (double pl : m.pathLengths()) EXPECT_LE(pl, 3.0 * 300.0 + 1e-9);  // |u| ≤ k
}

TEST(Mission, SameSeedSameNumbersAndAnotherSeedOthers) {
  const Scenario sc = test::paperScenario(50.0, 30.0);
  Mission a(sc, {3, std::nullopt}), b(sc, {3, std::nullopt}), c(sc, {4, std::nullopt});
  a.run();
  b.run();
  c.run();
  ASSERT_EQ(a.metrics().samples().size(), b.metrics().samples().size());
  for (std::size_t i = 0; i < a.metrics().samples().size(); ++i)
    ASSERT_EQ(a.metrics().samples()[i].rmsError, b.metrics().samples()[i].rmsError) << i;
  for (std::size_t i = 0; i < a.positions().size(); ++i)
    EXPECT_EQ(a.positions()[i], b.positions()[i]);
  EXPECT_NE(a.positions()[0], c.positions()[0]);
}

TEST(Mission, ExplicitStartsAndAConstantPowerOverride) {
  Scenario sc = test::paperScenario(50.0, 1.0);
  sc.classes[0].count = 2;
  sc.classes[0].starts = {Vec2(20, 20), Vec2(80, 80)};
  PowerParams k;
  k.law = "constant";
  k.k = 500.0;
  Mission m(sc, {std::nullopt, k});
  EXPECT_EQ(m.positions()[0], Vec2(20, 20));
  EXPECT_EQ(m.positions()[1], Vec2(80, 80));
  EXPECT_EQ(m.powerName(), "500");
  m.step();
  EXPECT_DOUBLE_EQ(m.metrics().last().meanPower, 500.0);
  // Two disjoint footprints of K = 500 deposit 500·πR²·gain each over the step: the map's
  // total is the sum of the deposits (σ̃ integrates to πR² in cell units).
  double total = 0.0;
  for (double v : m.map().insideValues()) total += v;
  const double perAgent = 500.0 * m.map().depositGain(0.1) * M_PI * 100.0;
  EXPECT_NEAR(total, 2.0 * perAgent, 1e-9 * total);
}

TEST(Mission, HeterogeneousTeamKeepsEachClassParameters) {
  Scenario sc = test::paperScenario(50.0, 5.0);
  AgentClass mower;
  mower.name = "mower";
  mower.shape = "disk";
  mower.motion.radius = 5.0;
  mower.motion.maxSpeed = 1.0;
  mower.count = 2;
  sc.classes.push_back(mower);
  Mission m(sc);
  ASSERT_EQ(m.agents().size(), 8u);
  EXPECT_EQ(m.agents()[7].shape().name(), "disk");
  EXPECT_DOUBLE_EQ(m.agents()[7].radius(), 5.0);
  EXPECT_EQ(m.agentClass()[7], 1);
  m.run();
  EXPECT_LE(m.pathLengths()[7], 1.0 * 5.0 + 1e-9);
}

TEST(Mission, AroundWallsNoBodyEntersAnObstacleAndNoObjectiveLiesInOne) {
  // The paper's team on 100 × 100 split by a wall at x ∈ [50, 52) with one door y ∈ [45, 55)
  // and a 10 × 10 pillar at [20, 30)²; 200 time units. Every step: no agent's cell occupied,
  // every objective in a free cell of D_x; the mission's incursion count stays 0.
  auto d = test::squareDomain(100.0, 100.0);
  test::addWall(*d, 50, 0, 51, 44);
  test::addWall(*d, 50, 55, 51, 99);
  test::addWall(*d, 20, 20, 29, 29);
  Mission m(test::paperScenario(50.0, 200.0), d, Mission::Options{3, std::nullopt});
  int objectivesSeen = 0;
  int crossings = 0;  // an agent passing from one side of the wall to the other
  std::vector<bool> left;
  for (const Vec2& p : m.positions()) left.push_back(p.x() < 51.0);
  while (!m.done()) {
    m.step();
    for (std::size_t i = 0; i < left.size(); ++i) {
      const Vec2& p = m.positions()[i];
      if ((p.x() < 51.0) != left[i]) ++crossings;
      left[i] = p.x() < 51.0;
      const auto c = d->cellAt(p);
      ASSERT_TRUE(!c || !d->occupied(c->cx, c->cy)) << p.transpose() << " at " << m.time();
    }
    for (const Objective& o : m.selector().objectives()) {
      ++objectivesSeen;
      ASSERT_FALSE(d->occupied(o.cell.cx, o.cell.cy)) << o.position.transpose();
      ASSERT_TRUE(d->inside(o.cell.cx, o.cell.cy));
      const auto c = d->cellAt(o.position);
      ASSERT_TRUE(c && !d->occupied(c->cx, c->cy));
    }
  }
  EXPECT_GT(objectivesSeen, 0);
  EXPECT_EQ(m.obstacleIncursions(), 0);
  EXPECT_GT(crossings, 0);  // through the door, the only way
}

TEST(Mission, AUnicycleTeamMovesByTheExactStepOfItsSaturatedCommand) {
  Scenario sc = test::paperScenario(50.0, 20.0);
  sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;
  sc.classes[0].kinematics.offset = 0.5;
  sc.classes[0].kinematics.omegaMax = 2.0;
  Mission m(sc, {5, std::nullopt});
  // The starts are the single integrator's (teamStarts); the headings the seed's own.
  EXPECT_EQ(teamStarts(sc, m.map().domain(), 5)[3], m.poses()[3].p);
  EXPECT_EQ(teamHeadings(sc, 5)[3], m.poses()[3].theta);
  const Kinematics k(sc.classes[0].kinematics, sc.classes[0].motion.maxSpeed);
  double turned = 0.0;
  for (int step = 0; step < 200; ++step) {
    const std::vector<Pose> before = m.poses();
    const std::vector<double> paths = m.pathLengths();
    m.step();
    for (std::size_t i = 0; i < before.size(); ++i) {
      const AgentDecision& d = m.agents()[i].last();
      const BaseCommand c = k.command(d.motion.u, before[i].theta);
      ASSERT_EQ(d.base.v, c.v);
      ASSERT_EQ(d.base.omega, c.omega);
      ASSERT_LE(std::abs(c.v), 3.0 * (1 + 1e-15));
      ASSERT_LE(std::abs(c.omega), 2.0 * (1 + 1e-15));
      const Pose want = unicycleStep(before[i], c, 0.1);
      ASSERT_EQ(m.poses()[i].p, want.p) << step << " " << i;
      ASSERT_EQ(m.poses()[i].theta, want.theta);
      ASSERT_EQ(m.positions()[i], k.controlledPoint(m.poses()[i]));  // the footprint's centre
      ASSERT_NEAR(m.pathLengths()[i] - paths[i], std::abs(c.v) * 0.1, 1e-12);  // the arc
      turned += std::abs(c.omega) * 0.1;
    }
  }
  EXPECT_GT(turned, 1.0);  // the team did turn
  EXPECT_LT(m.metrics().last().rmsError, 50.0);
}

TEST(Mission, TheSameSeedGivesAUnicycleTeamTheSameHeadingsAndAnotherSeedOthers) {
  Scenario sc = test::paperScenario(50.0, 1.0);
  sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;
  const std::vector<double> a = teamHeadings(sc, 3), b = teamHeadings(sc, 3),
                            c = teamHeadings(sc, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (double h : a) {
    EXPECT_GE(h, -kPi);
    EXPECT_LT(h, kPi);
  }
  // A single integrator has no heading.
  for (double h : teamHeadings(test::paperScenario(), 3)) EXPECT_EQ(h, 0.0);
  // Explicit headings, wrapped to [−π, π]; the random ones of another class stay as they
  // were (one draw per agent whether used or not).
  Scenario two = sc;
  two.classes[0].count = 2;
  two.classes[0].headings = {0.5, 3.0 * kPi / 2};
  AgentClass other = sc.classes[0];
  other.name = "other";
  other.count = 3;
  two.classes.push_back(other);
  const std::vector<double> h = teamHeadings(two, 3);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_EQ(h[0], 0.5);
  EXPECT_NEAR(h[1], -kPi / 2, 1e-15);
  for (std::size_t i = 2; i < 5; ++i) EXPECT_EQ(h[i], a[i]);
  Mission m(two, {3, std::nullopt});
  EXPECT_EQ(m.poses()[0].theta, 0.5);
  EXPECT_EQ(m.poses()[4].theta, a[4]);
}

/// 20 robots of the paper's class on 50 × 50 for 100 time units: they meet often.
Scenario crowd(double minSeparation) {
  Scenario sc = test::paperScenario(50.0, 100.0);
  sc.geometry.xMax = sc.geometry.yMax = 50.0;
  sc.classes[0].count = 20;
  sc.classes[0].bodyRadius = 1.0;
  sc.safety.minSeparation = minSeparation;
  return sc;
}

TEST(Mission, WithSafetyNoTwoRobotsComeCloserThanMinSeparation) {
  Mission off(crowd(0.0), {5, std::nullopt});
  off.run();
  EXPECT_LT(off.minSeparation(), 2.5);  // without the filter they do meet
  EXPECT_EQ(off.avoidanceActiveSteps(), 0);
  Mission on(crowd(2.5), {5, std::nullopt});
  EXPECT_GE(on.minSeparation(), 2.5);  // the starts, redrawn apart
  on.run();
  EXPECT_GE(on.minSeparation(), 2.5);
  EXPECT_GT(on.avoidanceActiveSteps(), 0);
  EXPECT_LT(on.avoidanceActiveSteps(), 20 * 1000);
  // The filter keeps |u| ≤ k (the disk is part of its set) and moves as it commands.
  for (double pl : on.pathLengths()) EXPECT_LE(pl, 3.0 * 100.0 + 1e-9);
}

TEST(Mission, MinSeparationIsMeasuredFromTheStarts) {
  Scenario sc = test::paperScenario(50.0, 0.1);
  sc.classes[0].count = 3;
  sc.classes[0].starts = {Vec2(10, 10), Vec2(13, 14), Vec2(50, 50)};
  Mission m(sc);
  EXPECT_DOUBLE_EQ(m.minSeparation(), 5.0);
  sc.classes[0].count = 1;
  sc.classes[0].starts = {Vec2(10, 10)};
  EXPECT_EQ(Mission(sc).minSeparation(), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace cov
