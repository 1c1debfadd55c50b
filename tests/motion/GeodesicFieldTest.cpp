#include <cov/motion/GeodesicField.h>
#include <cov/motion/WallGuard.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>

namespace cov {
namespace {

// A 10 × 10 grid (h = 1) with an L-shaped wall: the column cx = 5, cy = 0..6, and the arm
// cy = 6, cx = 6..7 (the └ turned toward the goal). From cell A = (2, 2) to B = (8, 2) the
// straight line is 6 long; on the 8-connected grid without corner cutting the way goes up
// over the column and back down past the arm: A → (4, 7) is 2 diagonal and 3 straight
// steps, (4, 7) → (8, 7) four, (8, 7) → (8, 2) five: 12 + 2√2.
std::shared_ptr<Domain> lDomain() {
  auto d = test::squareDomain(10.0, 10.0);
  test::addWall(*d, 5, 0, 5, 6);
  test::addWall(*d, 6, 6, 7, 6);
  return d;
}

TEST(GeodesicField, ThePathAroundAnLShapedWallIsTheGridGeodesic) {
  const auto d = lDomain();
  GeodesicField f(d, 0.0);
  const Vec2 b = d->cellCentre(8, 2);
  f.setGoal(b);
  EXPECT_EQ(f.distance(d->linearIndex(8, 2)), 0.0);
  EXPECT_NEAR(f.distance(d->linearIndex(2, 2)), 12.0 + 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.distance(d->linearIndex(8, 7)), 5.0, 1e-12);
  EXPECT_NEAR(f.distance(d->linearIndex(4, 7)), 9.0, 1e-12);
  EXPECT_EQ(f.distance(d->linearIndex(5, 3)), std::numeric_limits<double>::infinity());  // wall
  // From beside B the goal is in plain view: the straight line, eq. (11).
  const auto near = f.guide(d->cellCentre(8, 4), 10);
  ASSERT_TRUE(near);
  EXPECT_NEAR(near->direction.y(), -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(near->distance, 2.0);
  // From A the guide heads up (not at B, to the right) to a cell it sees straight: its
  // distance lies between the taut string over the corners (5, 7) and (8, 7),
  // √26.5 + 3 + √20.5 = 12.676, and the grid geodesic.
  const auto far = f.guide(d->cellCentre(2, 2), 10);
  ASSERT_TRUE(far);
  EXPECT_GE(far->distance, std::sqrt(26.5) + 3.0 + std::sqrt(20.5));
  EXPECT_LE(far->distance, 12.0 + 2.0 * std::sqrt(2.0) + 1e-12);
  EXPECT_GT(far->direction.y(), 0.5);
}

TEST(GeodesicField, ABodyFollowingItReachesTheGoalAroundTheWallWithoutTouchingIt) {
  // The global law alone (|u| = 3, the guide's direction) and the wall guard, r = 0.3: from
  // A the robot reaches B; its path is at least the geodesic between cell centres minus
  // what the straight pulls cut off, and it never overlaps the wall.
  const auto d = lDomain();
  const double r = 0.3;
  GeodesicField f(d, r);
  const Vec2 b = d->cellCentre(8, 2);
  f.setGoal(b);
  Vec2 p = d->cellCentre(2, 2);
  double path = 0.0;
  int k = 0;
  for (; k < 400 && (p - b).norm() > 0.05; ++k) {
    const auto g = f.guide(p, 10);
    ASSERT_TRUE(g) << "step " << k << " at " << p.transpose();
    const Vec2 u =
        guardWalls(*d, r, p, 3.0 * std::tanh(2.0 * g->distance / 10.0) * g->direction, 0.1);
    p += u * 0.1;
    path += u.norm() * 0.1;
    ASSERT_FALSE(overlapsObstacle(*d, p, r)) << "step " << k;
  }
  EXPECT_LE((p - b).norm(), 0.05);
  // At least the taut string over the corners (12.676, above); the straight line through the
  // wall would be 6.
  EXPECT_GT(path, std::sqrt(26.5) + 3.0 + std::sqrt(20.5));
  EXPECT_LT(path, 12.0 + 2.0 * std::sqrt(2.0) + 0.5);
}

TEST(GeodesicField, NoFieldForAGoalOffTheGridOrInAWall) {
  const auto d = lDomain();
  GeodesicField f(d, 0.0);
  f.setGoal({-3.0, 5.0});
  EXPECT_FALSE(f.guide({2.5, 2.5}, 10));
  f.setGoal(d->cellCentre(5, 3));
  EXPECT_FALSE(f.guide({2.5, 2.5}, 10));
}

}  // namespace
}  // namespace cov
