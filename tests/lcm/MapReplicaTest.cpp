// MapReplica: lockstep waits for the contributors and applies them in id order; a late
// replica rebuilds itself from a keyframe and the newer deltas.
#include <cov/net/MapReplica.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cov::net {
namespace {

std::shared_ptr<const Domain> smallDomain() {
  Domain::Geometry g;
  g.xMax = 20;
  g.yMax = 10;
  return std::make_shared<Domain>(g);
}

coverage_delta_t deltaOf(int agent, std::int64_t tick, double stamp, int cx, double v) {
  coverage_delta_t d;
  d.agent = agent;
  d.tick = tick;
  d.prev_tick = -1;
  d.stamp = stamp;
  d.cx0 = cx;
  d.cy0 = 2;
  d.width = 1;
  d.height = 1;
  d.n = 1;
  d.increments = {v};
  return d;
}

tick_t tickOf(std::int64_t k, double t, std::vector<int> contributors) {
  tick_t m;
  m.tick = k;
  m.t = t;
  m.total_ticks = 100;
  m.n_agents = 2;
  m.poses.resize(2);
  m.contributors = contributors;
  m.n_contributors = static_cast<int>(contributors.size());
  return m;
}

TEST(MapReplica, LockstepWaitsForEveryContributorOfThePreviousStep) {
  MapReplica r(smallDomain(), -0.005, 0.0025, 0.1, 2, Mode::kLockstep);
  r.startEmpty();
  EXPECT_TRUE(r.advanceTo(tickOf(0, 0.0, {})));
  r.addDelta(deltaOf(1, 0, 0.1, 3, 2.0));
  EXPECT_FALSE(r.advanceTo(tickOf(1, 0.1, {0, 1})));  // agent 0's delta is missing
  EXPECT_EQ(r.tick(), 0);
  r.addDelta(deltaOf(0, 0, 0.1, 3, 1.0));
  EXPECT_TRUE(r.advanceTo(tickOf(1, 0.1, {0, 1})));
  EXPECT_EQ(r.tick(), 1);
  EXPECT_DOUBLE_EQ(r.map().value(3, 2), 3.0);
  // A deposit of a non-contributor is not part of the truth: never applied.
  r.addDelta(deltaOf(0, 1, 0.2, 5, 1.0));
  r.addDelta(deltaOf(1, 1, 0.2, 6, 1.0));
  EXPECT_TRUE(r.advanceTo(tickOf(2, 0.2, {1})));
  EXPECT_EQ(r.map().value(5, 2), 0.0);
  EXPECT_DOUBLE_EQ(r.map().value(6, 2), 1.0);
  EXPECT_EQ(r.appliedTicks()[1], 1);
  // A delta lost on the bus: the caller gives up waiting and the loss is counted.
  r.addDelta(deltaOf(1, 2, 0.3, 8, 1.0));
  EXPECT_FALSE(r.advanceTo(tickOf(3, 0.3, {0, 1})));
  EXPECT_TRUE(r.advanceTo(tickOf(3, 0.3, {0, 1}), true));
  EXPECT_EQ(r.missingDeltas(), 1);
  EXPECT_DOUBLE_EQ(r.map().value(8, 2), 1.0);
}

TEST(MapReplica, RealtimeAgesALateDeltaAndALateReplicaSyncsFromAKeyframe) {
  const double A = -0.005;
  MapReplica a(smallDomain(), A, 0.0025, 0.1, 2, Mode::kRealtime);
  a.startEmpty();
  a.advanceTo(tickOf(0, 0.0, {}));
  a.addDelta(deltaOf(0, 0, 0.1, 3, 1.0));
  for (int k = 1; k <= 10; ++k) a.advanceTo(tickOf(k, 0.1 * k, {}));
  // A delta of step 0 that arrives at tick 10: aged by e^{A (t - 0.1)}.
  a.addDelta(deltaOf(1, 0, 0.1, 4, 1.0));
  EXPECT_NEAR(a.map().value(4, 2), std::exp(A * (a.map().time() - 0.1)), 1e-12);
  EXPECT_NEAR(a.map().value(3, 2), a.map().value(4, 2), 1e-12);

  // A replica that starts now: pending deltas, then a keyframe.
  MapReplica late(smallDomain(), A, 0.0025, 0.1, 2, Mode::kRealtime);
  late.addDelta(deltaOf(0, 10, 1.1, 7, 5.0));  // newer than the keyframe: kept
  late.addDelta(deltaOf(1, 0, 0.1, 4, 1.0));   // in the keyframe already: dropped
  std::vector<pose_t> poses(2);
  poses[1].agent = 1;
  poses[1].x = 3.5;
  auto tiles = a.keyframe(0, 8, poses);
  ASSERT_EQ(tiles.size(), 6u);  // 20×10 in 8×8 tiles: 3 × 2
  tiles[0].utime = 10;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    tiles[i].utime = 10;
    EXPECT_EQ(late.addTile(tiles[i], 0), i + 1 == tiles.size());
  }
  ASSERT_TRUE(late.synced());
  EXPECT_EQ(late.tick(), 10);
  ASSERT_EQ(late.lastKeyframe().poses().size(), 2u);  // the poses of the keyframe's tick
  EXPECT_EQ(late.lastKeyframe().poses()[1].x, 3.5);
  late.advanceTo(tickOf(11, 1.1, {}));
  a.addDelta(deltaOf(0, 10, 1.1, 7, 5.0));
  a.advanceTo(tickOf(11, 1.1, {}));
  for (int cx = 0; cx < 20; ++cx)
    EXPECT_NEAR(late.map().value(cx, 2), a.map().value(cx, 2), 1e-12) << cx;
}

coverage_delta_t chained(int agent, std::int64_t tick, std::int64_t prev, int cx, double v) {
  coverage_delta_t d = deltaOf(agent, tick, 0.1 * static_cast<double>(tick + 1), cx, v);
  d.prev_tick = prev;
  return d;
}

TEST(MapReplica, RealtimeKnowsWhatItMissedAndAppliesTheRepairedDeltaAgedOnceOnly) {
  const double A = -0.005;
  MapReplica onTime(smallDomain(), A, 0.0025, 0.1, 2, Mode::kRealtime);
  MapReplica lossy(smallDomain(), A, 0.0025, 0.1, 2, Mode::kRealtime);
  for (MapReplica* r : {&onTime, &lossy}) {
    r->startEmpty();
    r->advanceTo(tickOf(0, 0.0, {}));
  }
  // Agent 1 deposits over steps 0, 1 and 3 (it skipped step 2), each naming the one before.
  const coverage_delta_t d0 = chained(1, 0, -1, 3, 1.0), d1 = chained(1, 1, 0, 4, 2.0),
                         d3 = chained(1, 3, 1, 5, 4.0);
  onTime.addDelta(d0, 0.0);
  onTime.addDelta(d1, 0.0);
  onTime.addDelta(d3, 0.0);
  lossy.addDelta(d0, 0.0);
  lossy.addDelta(d3, 7.0);  // d1 lost: d3 names it
  EXPECT_EQ(lossy.missingCount(), 1u);
  std::vector<std::pair<int, std::int64_t>> missing;
  lossy.forEachMissing([&](int a, std::int64_t step, double since) {
    missing.emplace_back(a, step);
    EXPECT_EQ(since, 7.0);
  });
  EXPECT_EQ(missing, (std::vector<std::pair<int, std::int64_t>>{{1, 1}}));
  for (int k = 1; k <= 12; ++k) {
    onTime.advanceTo(tickOf(k, 0.1 * k, {}));
    lossy.advanceTo(tickOf(k, 0.1 * k, {}));
  }
  EXPECT_EQ(lossy.map().value(4, 2), 0.0);
  // The repair: step 1 arrives 11 steps late, after step 3 was applied, and lands aged
  // e^{A (t - 0.2)} as if on time (today's rule, a delta at or below the last applied step of
  // its agent is a duplicate, would drop it).
  lossy.addDelta(d1, 8.0);
  EXPECT_EQ(lossy.missingCount(), 0u);
  EXPECT_EQ(lossy.repaired(), 1);
  EXPECT_EQ(lossy.lateApplied(), 1);
  EXPECT_NEAR(lossy.map().value(4, 2), 2.0 * std::exp(A * (1.2 - 0.2)), 1e-12);
  for (int cx = 0; cx < 20; ++cx)
    EXPECT_NEAR(lossy.map().value(cx, 2), onTime.map().value(cx, 2), 1e-12) << cx;
  // Copies (a second answer, the coordinator's) change nothing.
  lossy.addDelta(d1, 9.0);
  lossy.addDelta(d3, 9.0);
  lossy.addDelta(d0, 9.0);
  EXPECT_EQ(lossy.duplicates(), 3);
  EXPECT_NEAR(lossy.map().value(4, 2), 2.0 * std::exp(A * (1.2 - 0.2)), 1e-12);
  EXPECT_FALSE(lossy.takeLoss());

  // A tail loss, told by a status (agent 1's last delta is step 9): missing until given up,
  // which is a loss for the caller to repair from a keyframe.
  lossy.expect(1, 9, 10.0);
  lossy.expect(1, 3, 10.0);  // held: nothing missing
  EXPECT_EQ(lossy.missingCount(), 1u);
  lossy.giveUp(1, 9);
  EXPECT_EQ(lossy.missingCount(), 0u);
  EXPECT_EQ(lossy.missingDeltas(), 1);
  EXPECT_TRUE(lossy.takeLoss());
}

TEST(MapReplica, LockstepIgnoresACopyOfADeltaItHolds) {
  MapReplica r(smallDomain(), -0.005, 0.0025, 0.1, 2, Mode::kLockstep);
  r.startEmpty();
  EXPECT_TRUE(r.advanceTo(tickOf(0, 0.0, {})));
  r.addDelta(deltaOf(1, 0, 0.1, 3, 2.0));
  r.addDelta(deltaOf(1, 0, 0.1, 3, 2.0));  // the owner's answer and the lost one's copy
  EXPECT_TRUE(r.advanceTo(tickOf(1, 0.1, {1})));
  r.addDelta(deltaOf(1, 0, 0.1, 3, 2.0));  // the coordinator's, after the step
  EXPECT_EQ(r.duplicates(), 2);
  EXPECT_EQ(r.lateDiscarded(), 0);
  EXPECT_DOUBLE_EQ(r.map().value(3, 2), 2.0);
}

}  // namespace
}  // namespace cov::net
