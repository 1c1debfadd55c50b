#include <cov/motion/WallGuard.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>

namespace cov {
namespace {

TEST(WallGuard, DistancesToTheOccupiedSquares) {
  auto d = test::squareDomain(10.0, 10.0);
  EXPECT_EQ(obstacleDistance(*d, {1, 1}, {2, 2}, 5.0), std::numeric_limits<double>::infinity());
  test::addWall(*d, 5, 0, 5, 9);  // the square [5, 6] × [0, 10]
  EXPECT_DOUBLE_EQ(obstacleDistance(*d, {3, 4}, {3, 4}, 5.0), 2.0);
  EXPECT_DOUBLE_EQ(obstacleDistance(*d, {3, 4}, {4.5, 6}, 5.0), 0.5);  // the nearer end
  EXPECT_DOUBLE_EQ(obstacleDistance(*d, {3, 4}, {7, 4}, 5.0), 0.0);    // crosses it
  EXPECT_EQ(obstacleDistance(*d, {3, 4}, {3, 4}, 1.5), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(overlapsObstacle(*d, {4.5, 5}, 0.5));  // touching is not overlapping
  EXPECT_TRUE(overlapsObstacle(*d, {4.6, 5}, 0.5));
  EXPECT_TRUE(overlapsObstacle(*d, {5.5, 5}, 0.0));  // a point in an occupied cell
  EXPECT_FALSE(overlapsObstacle(*d, {4.9, 5}, 0.0));
}

TEST(WallGuard, ARobotPushedIntoAWallStopsAtItAndSlidesAlong) {
  // A wall along x ∈ [10, 11] (cells cx = 10), a body of radius 0.5 at (8, 5), pushed at
  // k = 3 toward the wall and up at 1 for 400 steps of 0.1: it never overlaps the wall, ends
  // within one step (0.3) of it, and keeps the whole tangential motion: y = 5 + 400·0.1·1.
  auto d = test::squareDomain(20.0, 60.0);
  test::addWall(*d, 10, 0, 10, 59);
  const double r = 0.5;
  const double dt = 0.1;
  Vec2 p(8.0, 5.0);
  double closest = 1e9;
  for (int k = 0; k < 400; ++k) {
    const Vec2 u = guardWalls(*d, r, p, Vec2(3.0, 1.0), dt);
    EXPECT_LE(u.norm(), std::hypot(3.0, 1.0) + 1e-12);
    p += u * dt;
    ASSERT_FALSE(overlapsObstacle(*d, p, r)) << "step " << k << " at " << p.transpose();
    closest = std::min(closest, 10.0 - r - p.x());
  }
  EXPECT_GE(closest, 0.0);
  EXPECT_LT(10.0 - r - p.x(), 0.3 + 1e-9);
  EXPECT_NEAR(p.y(), 5.0 + 400 * dt * 1.0, 1e-9);
  // Head-on, the same: it stops short of the wall and stays still there.
  Vec2 q(8.0, 5.0);
  for (int k = 0; k < 200; ++k) {
    q += guardWalls(*d, r, q, Vec2(3.0, 0.0), dt) * dt;
    ASSERT_FALSE(overlapsObstacle(*d, q, r));
  }
  EXPECT_GT(q.x(), 10.0 - r - 0.3);
  EXPECT_DOUBLE_EQ(q.y(), 5.0);
}

TEST(WallGuard, IntoACornerItMovesAsFarAsIsClearAndNoFurther) {
  // A corner of two walls: cells cx = 10 (x ∈ [10, 11]) and cy = 10 (y ∈ [10, 11]). Pushed
  // diagonally into it at speed 3√2 from (8, 8) with r = 0.5, the body ends in the corner's
  // clear square (x, y ≤ 9.5) and never overlaps a wall.
  auto d = test::squareDomain(20.0, 20.0);
  test::addWall(*d, 10, 0, 10, 10);
  test::addWall(*d, 0, 10, 10, 10);
  Vec2 p(8.0, 8.0);
  for (int k = 0; k < 100; ++k) {
    p += guardWalls(*d, 0.5, p, Vec2(3.0, 3.0), 0.1) * 0.1;
    ASSERT_FALSE(overlapsObstacle(*d, p, 0.5)) << "step " << k;
  }
  EXPECT_LE(p.x(), 9.5);
  EXPECT_LE(p.y(), 9.5);
  EXPECT_GT(p.x(), 9.0);
  EXPECT_GT(p.y(), 9.0);
}

TEST(WallGuard, AUnicyclePushedIntoAWallNeverEntersItAlongItsArcs) {
  // The wall of the test above; a unicycle (offset 0.5, ω_max 2, k = 3) with a body of radius
  // 0.5 at (8, 5) heading 0.3 rad, its controlled point pushed at (3, 1) for 400 steps: its
  // exact arcs (Kinematics::step) never put the body into the wall, and it still gets along
  // the wall (y grows by more than 10) instead of stopping against it.
  auto d = test::squareDomain(20.0, 60.0);
  test::addWall(*d, 10, 0, 10, 59);
  const Kinematics k(KinematicsParams{KinematicsParams::kUnicycle, 0.5, 2.0}, 3.0);
  const double r = 0.5;
  const double dt = 0.1;
  Pose pose{Vec2(8.0, 5.0), 0.3};
  double nearest = 1e9;
  for (int n = 0; n < 400; ++n) {
    const Vec2 u = guardWalls(*d, r, pose, Vec2(3.0, 1.0), dt, k);
    const BaseCommand c = k.command(u, pose.theta);
    pose = k.step(pose, u, c, dt);
    ASSERT_FALSE(overlapsObstacle(*d, pose.p, r)) << "step " << n << " at " << pose.p.transpose();
    nearest = std::min(nearest, 10.0 - r - pose.p.x());
  }
  EXPECT_GE(nearest, 0.0);
  EXPECT_LT(nearest, 0.3);  // it did reach the wall
  EXPECT_GT(pose.p.y(), 15.0);
}

TEST(WallGuard, WithoutObstaclesTheVelocityIsUntouched) {
  auto d = test::squareDomain(10.0, 10.0);
  const Vec2 u(1e3, -2e3);  // even one that leaves the grid
  EXPECT_EQ(guardWalls(*d, 0.5, {5, 5}, u, 0.1), u);
}

}  // namespace
}  // namespace cov
