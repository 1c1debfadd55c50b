#include <cov/motion/SafetyFilter.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace cov {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

HalfPlane plane(double ax, double ay, double b) {
  const Vec2 a(ax, ay);
  return {a / a.norm(), b};
}

void expectNear(const Vec2& got, const Vec2& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x(), want.x(), tol) << "got (" << got.x() << ", " << got.y() << ")";
  EXPECT_NEAR(got.y(), want.y(), tol) << "got (" << got.x() << ", " << got.y() << ")";
}

TEST(NearestFeasible, AFeasibleVelocityIsKept) {
  const HalfPlane p[] = {plane(-1, 0, -5)};  // u.x ≤ 5
  const auto u = nearestFeasible(Vec2(3, 1), p, 1, 3.5);
  ASSERT_TRUE(u);
  EXPECT_EQ(*u, Vec2(3, 1));
}

TEST(NearestFeasible, HeadOnTheProjectionIsTheTangentialComponent) {
  // A neighbour straight ahead on +x at the barrier: n·u ≥ 0 with n = (−1, 0). Of (3, 1) only
  // the part along the tangent stays.
  const HalfPlane p[] = {plane(-1, 0, 0)};
  const auto u = nearestFeasible(Vec2(3, 1), p, 1, kInf);
  ASSERT_TRUE(u);
  expectNear(*u, Vec2(0, 1));
}

TEST(NearestFeasible, TwoConstraintsMeetAtTheirVertex) {
  // u.x ≤ 1 and u.y ≤ 1 from (3, 3): the corner (1, 1); from (3, 0) only the first binds.
  const HalfPlane p[] = {plane(-1, 0, -1), plane(0, -1, -1)};
  auto u = nearestFeasible(Vec2(3, 3), p, 2, kInf);
  ASSERT_TRUE(u);
  expectNear(*u, Vec2(1, 1));
  u = nearestFeasible(Vec2(3, 0), p, 2, kInf);
  ASSERT_TRUE(u);
  expectNear(*u, Vec2(1, 0));
  // Two oblique planes, u.x + u.y ≤ 0 and u.x − u.y ≤ 0, from (2, 1): the projection onto the
  // first, (0.5, −0.5), breaks the second; onto the second, (1.5, 1.5), the first: the vertex 0.
  const HalfPlane q[] = {plane(-1, -1, 0), plane(-1, 1, 0)};
  u = nearestFeasible(Vec2(2, 1), q, 2, kInf);
  ASSERT_TRUE(u);
  expectNear(*u, Vec2(0, 0));
}

TEST(NearestFeasible, ThePlaneMeetsTheSpeedDisk) {
  // u.x ≥ 4 within |u| ≤ 5, from (0, 5): the projection onto the line, (4, 5), is too fast;
  // the nearest point of the set is where the line meets the circle, (4, 3).
  const HalfPlane p[] = {plane(1, 0, 4)};
  const auto u = nearestFeasible(Vec2(0, 5), p, 1, 5.0);
  ASSERT_TRUE(u);
  expectNear(*u, Vec2(4, 3));
  // A nominal faster than the disk, no plane: scaled onto the circle.
  const auto v = nearestFeasible(Vec2(6, 8), p, 0, 5.0);
  ASSERT_TRUE(v);
  expectNear(*v, Vec2(3, 4));
}

TEST(NearestFeasible, AnEmptySetHasNoPoint) {
  const HalfPlane p[] = {plane(1, 0, 4)};  // u.x ≥ 4 beyond |u| ≤ 3
  EXPECT_FALSE(nearestFeasible(Vec2(1, 0), p, 1, 3.0));
  const HalfPlane q[] = {plane(1, 0, 1), plane(-1, 0, 1)};  // u.x ≥ 1 and u.x ≤ −1
  EXPECT_FALSE(nearestFeasible(Vec2(0, 0), q, 2, kInf));
}

SafetyBody body(double x, double y, double maxSpeed, double age = 0.0) {
  SafetyBody b;
  b.point = Vec2(x, y);
  b.maxSpeed = maxSpeed;
  b.age = age;
  return b;
}

ControlSet disk(double k) {
  ControlSet s;
  s.maxSpeed = k;
  return s;
}

TEST(SafetyFilter, EachOfTwoTakesHalfTheGap) {
  // d = 2 at distance 3, dt = 0.1: the gap is 1, each may close 0.5 of it in the step, so
  // the speed toward the other is at most 0.5 / 0.1 = 5 (less the rounding margin 1e-9·d).
  SafetyFilter f({2.0}, 2);
  const std::vector<SafetyBody> team{body(0, 0, 10), body(3, 0, 10)};
  const SafetyResult& r = f.filter(0, team, Vec2(10, 0), 0.1, disk(10));
  EXPECT_TRUE(r.active);
  EXPECT_EQ(r.constraints, 1);
  expectNear(r.u, Vec2(5, 0), 1e-7);
  EXPECT_LE(r.u.x(), 5.0);
  // Away from the neighbour, or across, nothing changes.
  EXPECT_FALSE(f.filter(0, team, Vec2(-10, 0), 0.1, disk(10)).active);
  EXPECT_EQ(f.last().u, Vec2(-10, 0));
  EXPECT_FALSE(f.filter(0, team, Vec2(0, 10), 0.1, disk(10)).active);
  // Far neighbours do not even make a plane: 3 + 2·10·0.1 = 5 away is beyond reach.
  const std::vector<SafetyBody> far{body(0, 0, 10), body(5.01, 0, 10)};
  EXPECT_EQ(f.filter(0, far, Vec2(10, 0), 0.1, disk(10)).constraints, 0);
}

TEST(SafetyFilter, AtTheBarrierHeadOnOnlyTheTangentStays) {
  SafetyFilter f({2.5}, 2);
  const std::vector<SafetyBody> team{body(0, 0, 3), body(2.5, 0, 3)};
  const SafetyResult& r = f.filter(0, team, Vec2(2.4, 0.7), 0.1, disk(3));
  EXPECT_TRUE(r.active);
  expectNear(r.u, Vec2(0, 0.7), 1e-7);  // and a push apart of at most the margin's 1.25e-8
  EXPECT_LE(r.u.x(), 0.0);
}

TEST(SafetyFilter, TwoRobotsDrivenHeadOnNeverComeCloserThanDMin) {
  // Two robots at speed 3 straight at each other, then slightly off the line (0.3 apart
  // across it): every step's distance stays ≥ d_min; off the line they slide past each other.
  for (const double across : {0.0, 0.3}) {
    SCOPED_TRACE(across);
    const double d = 2.5, dt = 0.1;
    SafetyFilter f({d}, 2);
    std::vector<SafetyBody> team{body(-10, 0, 3), body(10, across, 3)};
    double closest = kInf;
    for (int step = 0; step < 200; ++step) {
      const Vec2 u0 = f.filter(0, team, Vec2(3, 0), dt, disk(3)).u;
      const Vec2 u1 = f.filter(1, team, Vec2(-3, 0), dt, disk(3)).u;
      EXPECT_LE(u0.norm(), 3.0 * (1 + 1e-12));
      team[0].point += u0 * dt;
      team[1].point += u1 * dt;
      closest = std::min(closest, (team[0].point - team[1].point).norm());
    }
    EXPECT_GE(closest, d);
    if (across == 0.0) {
      EXPECT_NEAR(closest, d, 1e-6);  // they stop at the barrier, face to face
    } else {
      EXPECT_GT(team[0].point.x(), team[1].point.x());  // passed
    }
  }
}

TEST(SafetyFilter, AStaleNeighbourIsInflatedByItsSpeedTimesItsAge) {
  // d = 1, j at 3.5 straight ahead, our top speed 5. Fresh: a gap of 2.5, our half 1.25 in
  // 0.1: no bound below 5 (no plane at all). One time unit old at speed 2: it may be
  // 2·(1 + 0.1) = 2.2 nearer by the step's end, a gap of 0.3 that is all ours: u.x ≤ 3.
  SafetyFilter f({1.0}, 2);
  std::vector<SafetyBody> team{body(0, 0, 5), body(3.5, 0, 2)};
  EXPECT_FALSE(f.filter(0, team, Vec2(5, 0), 0.1, disk(5)).active);
  EXPECT_EQ(f.last().constraints, 0);
  team[1].age = 1.0;
  const SafetyResult& r = f.filter(0, team, Vec2(5, 0), 0.1, disk(5));
  EXPECT_TRUE(r.active);
  expectNear(r.u, Vec2(3, 0), 1e-7);
  // Two time units old: it may already be upon us (3.5 − 2·2.1 − 1 < 0): no velocity of the
  // disk keeps the margin, the filter stops.
  team[1].age = 2.0;
  const SafetyResult& s = f.filter(0, team, Vec2(5, 0), 0.1, disk(5));
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.u, Vec2(0, 0));
}

TEST(SafetyFilter, BoxedInTheSingleIntegratorKeepsOnlyWhatEveryGapAllows) {
  // Neighbours 10⁻⁶ beyond d_min on both sides along x, above and below: each leaves half
  // the gap (10⁻⁶ less the rounding margin 10⁻⁹·d_min) over 0.1 of speed toward it, so u is
  // the corner of that small square;
  // u = 0 keeps every plane, so the filter finds a velocity and does not fall back to a stop.
  const double e = 1e-6;
  SafetyFilter f({1.0}, 5);
  const std::vector<SafetyBody> team{body(0, 0, 3), body(1 + e, 0, 3), body(-1 - e, 0, 3),
                                     body(0, 1 + e, 3), body(0, -1 - e, 3)};
  const SafetyResult& r = f.filter(0, team, Vec2(2, 1), 0.1, disk(3));
  EXPECT_TRUE(r.active);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.constraints, 4);
  const double w = 0.5 * (e - 1e-9) / 0.1;
  expectNear(r.u, Vec2(w, w), 1e-15);
}

TEST(SafetyFilter, ClosestPairIsTheSmallestDistance) {
  EXPECT_EQ(closestPair({Vec2(0, 0)}), kInf);
  EXPECT_DOUBLE_EQ(closestPair({Vec2(0, 0), Vec2(10, 0), Vec2(13, 4), Vec2(-7, 0)}), 5.0);
}

// Teams of 32 and more take the sweep along x: a 40 × 25 lattice of spacing 7 with one point
// added 0.625 (0.375, 0.5) from a lattice point, listed out of order; a column of 50 points (one x,
// every pair within the sweep's strip) 2 apart with one gap of 1.25.
TEST(SafetyFilter, ClosestPairOfALargeTeam) {
  std::vector<Vec2> lattice;
  for (int j = 24; j >= 0; --j)
    for (int i = 0; i < 40; ++i) lattice.emplace_back(7.0 * ((i * 17) % 40), 7.0 * j);
  EXPECT_EQ(closestPair(lattice), 7.0);
  lattice.emplace_back(7.0 * 13 + 0.375, 7.0 * 9 + 0.5);
  EXPECT_EQ(closestPair(lattice), 0.625);
  std::vector<Vec2> column;
  for (int k = 0; k < 50; ++k) column.emplace_back(3.0, 2.0 * k + (k > 30 ? -0.75 : 0.0));
  EXPECT_EQ(closestPair(column), 1.25);
}

TEST(SafetyFilter, NeedsAPositiveSeparation) {
  EXPECT_THROW(SafetyFilter({0.0}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace cov
