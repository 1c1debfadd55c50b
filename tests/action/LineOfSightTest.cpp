#include <cov/action/LineOfSight.h>
#include <cov/motion/Footprint.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

namespace cov {
namespace {

// A 20 × 20 grid with a wall at cx = 10, cy = 5..14. From p = (5.5, 18.5) the cell (15, 18)
// is in view along its row (y = 18.5 passes above the wall); the segment to (15, 10) crosses
// x ∈ [10, 11] at y ∈ [13.8, 14.7]: cell (10, 14), the wall.
std::shared_ptr<Domain> walled() {
  auto d = test::squareDomain(20.0, 20.0);
  test::addWall(*d, 10, 5, 10, 14);
  return d;
}

TEST(LineOfSight, ACellBehindAWallIsOutOfSight) {
  const auto d = walled();
  const Vec2 p(5.5, 18.5);
  EXPECT_TRUE(inSight(*d, p, 15, 18));
  EXPECT_FALSE(inSight(*d, p, 15, 10));
  EXPECT_TRUE(inSight(*d, p, 9, 10));  // on p's side of the wall
  EXPECT_TRUE(inSight(*d, p, 5, 18));  // p's own cell
  EXPECT_TRUE(inSight(*d, p, 12, 15));  // past the wall's top end: y 18.5 → 15.5 over x 5.5 → 12.5
  EXPECT_FALSE(inSight(*d, {15.5, 10.5}, 5, 10));  // and the other way round
}

TEST(LineOfSight, TheFootprintActsOnlyOnTheCellsInSight) {
  // R = 13 from p = (5.5, 18.5) on the quadratic shape σ = 3(1 − ρ²)²: the cell (15, 10) at
  // ρ² = (10² + 8²)/169 gets nothing with the line of sight and its σ without; (15, 18),
  // ρ² = 100/169, gets its σ either way.
  const auto d = walled();
  const CoverageMap map = test::paperMap(d);
  const QuadraticShape shape;
  const Vec2 p(5.5, 18.5);
  const double R = 13.0;
  CoveragePatch plain, sighted;
  std::vector<double> sight;
  const FootprintIntegrals a = Footprint::evaluate(map, shape, R, p, plain);
  const FootprintIntegrals b = Footprint::evaluate(map, shape, R, p, sighted, &sight);
  const auto at = [](const CoveragePatch& c, int cx, int cy) {
    return c.at(cx - c.cx0, cy - c.cy0);
  };
  const double behind = 1.0 - (100.0 + 64.0) / 169.0;
  const double inView = 1.0 - 100.0 / 169.0;
  EXPECT_NEAR(at(plain, 15, 10), 3.0 * behind * behind, 1e-12);
  EXPECT_EQ(at(sighted, 15, 10), 0.0);
  EXPECT_NEAR(at(plain, 15, 18), 3.0 * inView * inView, 1e-12);
  EXPECT_NEAR(at(sighted, 15, 18), 3.0 * inView * inView, 1e-12);
  EXPECT_EQ(at(sighted, 10, 10), 0.0);  // the wall itself: outside D_x
  EXPECT_LT(b.cells, a.cells);          // the shadow's cells are gone
  EXPECT_LT(b.normaliser, a.normaliser);
}

}  // namespace
}  // namespace cov
