#include <cov/motion/WallGuard.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>
#include <vector>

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

TEST(WallGuard, AUnicyclePushedIntoAWallKeepsItsControlledPointsDiscOffItAndSlides) {
  // The wall of the test above; a unicycle (offset ℓ = 0.5, ω_max 2, k = 3) with a body of
  // radius 0.5 at (8, 5) heading 0.3 rad, its controlled point z pushed at (3, 1) for 400
  // steps. The guard keeps z's disc of radius r + ℓ = 1 off the wall along z's exact arcs, and
  // z's disc of r + ℓ + b where each step ends, b = √(3² + 1²)·2·0.1²/2 (stepDeviation): the
  // body never overlaps the wall, z reaches the wall's clearance and then slides along it at
  // the tangential speed 1, as a single integrator of radius r + ℓ + b does (the test above:
  // y = 5 + 40 but for the approach, which takes 0.7 time units at most: y > 44).
  auto d = test::squareDomain(20.0, 60.0);
  test::addWall(*d, 10, 0, 10, 59);
  const Kinematics k(KinematicsParams{KinematicsParams::kUnicycle, 0.5, 2.0}, 3.0);
  const double r = 0.5;
  const double dt = 0.1;
  const double b = std::sqrt(10.0) * 2.0 * dt * dt / 2.0;
  EXPECT_DOUBLE_EQ(k.stepDeviation(dt), b);
  EXPECT_DOUBLE_EQ(controlledPointRadius(r, k, dt), r + 0.5 + b);
  EXPECT_DOUBLE_EQ(startRadius(r, k, dt), r + 1.0 + b);
  Pose pose{Vec2(8.0, 5.0), 0.3};
  double nearest = 1e9;  // z's least distance from the wall face x = 10, after each step
  for (int n = 0; n < 400; ++n) {
    const Vec2 u = guardWalls(*d, r, pose, Vec2(3.0, 1.0), dt, k);
    const BaseCommand c = k.command(u, pose.theta);
    pose = k.step(pose, u, c, dt);
    ASSERT_FALSE(overlapsObstacle(*d, pose.p, r)) << "step " << n << " at " << pose.p.transpose();
    const Vec2 z = k.controlledPoint(pose);
    ASSERT_GE(10.0 - z.x(), r + 0.5 + b) << "step " << n;
    nearest = std::min(nearest, 10.0 - z.x());
  }
  EXPECT_LT(nearest, r + 0.5 + b + 0.05);  // it did reach the wall (the tilts keep ~0.02 more)
  EXPECT_GT(k.controlledPoint(pose).y(), 44.0);
}

TEST(WallGuard, AUnicycleAtTheWallsClearanceTurnsAlongItInsteadOfStopping) {
  // z exactly at its clearance r + ℓ + b from the wall face x = 10 (r = 0, ℓ = 0.5), the
  // heading 3π/4 (up and away from the wall), u = (0, 3) along the wall: ż(0) = u, but the
  // robot turns clockwise at ω_max = 2 meanwhile and z's arc bends toward the wall. The guard does
  // not stop it: the arc's own margin over its chord fits in the buffer b, and where the chord
  // would end nearer the wall, u is tilted away. The guarded u keeps going up at the turn's pace
  // (more than 1 unit/time; saturated, |ż| = 3/(3·0.707/(0.5·2)) = 1.41) and is clear.
  auto d = test::squareDomain(20.0, 20.0);
  test::addWall(*d, 10, 0, 10, 19);
  const Kinematics k(KinematicsParams{KinematicsParams::kUnicycle, 0.5, 2.0}, 3.0);
  const double dt = 0.1;
  const double keep = wallClearance(*d, controlledPointRadius(0.0, k, dt));
  const double theta = 0.75 * 3.141592653589793;
  const Vec2 z(10.0 - keep, 5.0);
  const Pose pose{z - 0.5 * Vec2(std::cos(theta), std::sin(theta)), theta};
  const Vec2 u = guardWalls(*d, 0.0, pose, Vec2(0.0, 3.0), dt, k);
  EXPECT_GT(u.y(), 1.0);
  const Pose next = k.step(pose, u, k.command(u, theta), dt);
  EXPECT_GT(k.controlledPoint(next).y(), z.y() + 0.1);
  EXPECT_GE(10.0 - k.controlledPoint(next).x(), keep);
}

TEST(WallGuard, BesideAWallItsSlideKeepsTheSafetyFiltersHalfPlanes) {
  // A wall below y = 5 (cells cy ≤ 4); two point robots, d_min = 2.5, k = 3, dt = 0.1: B on
  // the wall at (10, 5.001), A above and left at (8, 6.6), 2.561 away, both driven at each
  // other (A toward B, B left along the wall at 3). The filter leaves B (−1.41, −1.27) (its
  // half of the 0.061 gap: n·u ≥ −0.30, n = (0.781, −0.625)), which points into the wall; the
  // guard's plain slide, (−1.41, 0), has n·u = −1.10 and takes more than B's half: the pair
  // ends the step 2.42 apart (2.33 at the closest). With the filter's planes the guard shortens B's
  // u and the pair never comes closer than d_min over 50 steps, B never in the wall.
  auto d = test::squareDomain(20.0, 20.0);
  test::addWall(*d, 0, 0, 19, 4);
  const double dt = 0.1;
  ControlSet set;
  set.maxSpeed = 3.0;
  for (const bool withPlanes : {false, true}) {
    SafetyFilter f(SafetyParams{2.5}, 2);
    std::vector<SafetyBody> team(2);
    team[0].point = Vec2(8.0, 6.6);
    team[1].point = Vec2(10.0, 5.001);
    for (SafetyBody& b : team) b.maxSpeed = 3.0;
    double closest = (team[0].point - team[1].point).norm();
    for (int n = 0; n < 50; ++n) {
      const Vec2 toB = (team[1].point - team[0].point).normalized();
      const Vec2 nominal[2] = {3.0 * toB, Vec2(-3.0, 0.0)};
      Vec2 u[2];
      for (std::size_t i = 0; i < 2; ++i) {
        const Vec2 filtered = f.filter(i, team, nominal[i], dt, set).u;
        u[i] = guardWalls(*d, 0.0, team[i].point, filtered, dt,
                          withPlanes ? f.neighbourPlanes() : PlaneSet{});
      }
      for (std::size_t i = 0; i < 2; ++i) {
        team[i].point += u[i] * dt;
        ASSERT_FALSE(overlapsObstacle(*d, team[i].point, 0.0)) << "step " << n;
      }
      closest = std::min(closest, (team[0].point - team[1].point).norm());
    }
    if (withPlanes)
      EXPECT_GE(closest, 2.5);
    else
      EXPECT_LT(closest, 2.45);  // the slide alone breaks the barrier
  }
}

TEST(WallGuard, WithoutObstaclesTheVelocityIsUntouched) {
  auto d = test::squareDomain(10.0, 10.0);
  const Vec2 u(1e3, -2e3);  // even one that leaves the grid
  EXPECT_EQ(guardWalls(*d, 0.5, {5, 5}, u, 0.1), u);
}

}  // namespace
}  // namespace cov
