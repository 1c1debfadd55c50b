#include <cov/objectives/NearestUncoveredSelector.h>
#include <gtest/gtest.h>
#include <helpers/MapBuilders.h>

#include <limits>
#include <random>

namespace cov {
namespace {

using test::mapWith;

// Λ = Λ* everywhere but at the given cells (Λ = 0).
std::vector<double> withUncovered(const Domain& d, const std::vector<CellIndex>& cells) {
  std::vector<double> v = test::coveredValues(d);
  for (const CellIndex& c : cells) v[d.linearIndex(c.cx, c.cy)] = 0.0;
  return v;
}

// A covered 20×20 map (Λ* = 50) with three uncovered cells: (3, 3), (10, 2), (15, 15).
std::vector<double> threeCells(const Domain& d) {
  std::vector<double> v = test::coveredValues(d);
  v[d.linearIndex(3, 3)] = 0.0;
  v[d.linearIndex(10, 2)] = 0.0;
  v[d.linearIndex(15, 15)] = 0.0;
  return v;
}

TEST(NearestUncoveredSelector, PicksTheNearestUncoveredCellCentre) {
  auto d = test::squareDomain(20, 20, 50.0);
  NearestUncoveredSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  // (9, 4): (10.5, 2.5) at d² = 4.5 beats (3.5, 3.5) at 30.5. (14, 13): (15.5, 15.5) at 8.5.
  s.update(mapWith(d, threeCells(*d)), {Vec2(9, 4), Vec2(14, 13)}, out);
  ASSERT_EQ(out.size(), 2u);
  ASSERT_TRUE(out[0].point);
  ASSERT_TRUE(out[1].point);
  EXPECT_EQ(*out[0].point, Vec2(10.5, 2.5));
  EXPECT_EQ(*out[1].point, Vec2(15.5, 15.5));
  EXPECT_EQ(out[0].objectiveId, -1);
}

TEST(NearestUncoveredSelector, AgentOutsideTheDomainGetsTheNearestCell) {
  auto d = test::squareDomain(20, 20, 50.0);
  NearestUncoveredSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  // (−30, 18): d² = 1332.5 to (3.5, 3.5), 1880.5 to (10.5, 2.5), 2076.5 to (15.5, 15.5).
  // (25, −40): 2016.5 to (10.5, 2.5), 2354.5 to (3.5, 3.5).
  s.update(mapWith(d, threeCells(*d)), {Vec2(-30, 18), Vec2(25, -40)}, out);
  ASSERT_TRUE(out[0].point);
  ASSERT_TRUE(out[1].point);
  EXPECT_EQ(*out[0].point, Vec2(3.5, 3.5));
  EXPECT_EQ(*out[1].point, Vec2(10.5, 2.5));
}

TEST(NearestUncoveredSelector, RingSearchLooksPastTheFirstRingWithAHit) {
  // Agent at (0.95, 0.05) in cell (0, 0). Cell (2, 2), ring 2, is at √8.405 = 2.90; cell (3, 0),
  // ring 3, at √6.705 = 2.59: nearer, although found later.
  auto d = test::squareDomain(10, 10, 50.0);
  const CoverageMap map = mapWith(d, withUncovered(*d, {{2, 2}, {3, 0}}));
  const auto c = nearestUncoveredCell(map, 0.2, Vec2(0.95, 0.05));
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, (CellIndex{3, 0}));
}

TEST(NearestUncoveredSelector, MatchesABruteForceSearch) {
  auto d = test::squareDomain(60, 40, 50.0);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> value(0.0, 50.0);
  std::uniform_real_distribution<double> px(-30.0, 90.0);
  std::uniform_real_distribution<double> py(-30.0, 70.0);
  for (int trial = 0; trial < 20; ++trial) {
    // Sparse uncovered cells: most at Λ = Λ*, a few random (uncovered when Λ < 40).
    std::vector<double> v = test::coveredValues(*d);
    for (int k = 0; k < 6; ++k) {
      v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)] = value(rng);
    }
    const CoverageMap map = mapWith(d, v);
    for (int a = 0; a < 10; ++a) {
      const Vec2 p(px(rng), py(rng));
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < d->cellCount(); ++i) {
        if (isUncovered(map, i, 0.2)) best = std::min(best, (d->cellCentre(i) - p).norm());
      }
      const auto c = nearestUncoveredCell(map, 0.2, p);
      if (std::isinf(best)) {
        EXPECT_FALSE(c);
        continue;
      }
      ASSERT_TRUE(c);
      EXPECT_DOUBLE_EQ((d->cellCentre(c->cx, c->cy) - p).norm(), best)
          << "trial " << trial << " p = " << p.transpose();
    }
  }
}

TEST(NearestUncoveredSelector, NothingUncoveredGivesNoPoint) {
  auto d = test::squareDomain(10, 10, 50.0);
  NearestUncoveredSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, test::coveredValues(*d)), {Vec2(5, 5), Vec2(-100, 300)}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].point);
  EXPECT_FALSE(out[1].point);
  EXPECT_TRUE(s.objectives().empty());
}

TEST(NearestUncoveredSelector, ObjectivesAreThePerAgentPoints) {
  auto d = test::squareDomain(20, 20, 50.0);
  std::vector<double> v = threeCells(*d);
  v[d->linearIndex(10, 2)] = 30.0;  // still uncovered: Λ* − Λ = 20 > 10
  NearestUncoveredSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v, 4.0), {Vec2(9, 4), Vec2(14, 13), Vec2(10, 1)}, out);
  const auto& o = s.objectives();
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].position, Vec2(10.5, 2.5));
  EXPECT_EQ(o[0].cell, (CellIndex{10, 2}));
  EXPECT_EQ(o[0].cells, 1u);
  EXPECT_DOUBLE_EQ(o[0].error, 20.0 * 20.0);
  EXPECT_DOUBLE_EQ(o[0].born, 4.0);
  EXPECT_EQ(o[1].position, Vec2(15.5, 15.5));
  EXPECT_DOUBLE_EQ(o[1].error, 2500.0);
  EXPECT_EQ(o[2].position, Vec2(10.5, 2.5));  // two agents may share a cell
  EXPECT_EQ(o[0].id, -1);
}

TEST(NearestUncoveredSelector, RejectsATolerancePastOne) {
  ObjectiveParams p;
  p.tolerance = -0.1;
  EXPECT_THROW(NearestUncoveredSelector{p}, std::invalid_argument);
}

}  // namespace
}  // namespace cov
