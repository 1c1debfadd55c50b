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

}  // namespace
}  // namespace cov::net
