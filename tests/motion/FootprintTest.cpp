#include <cov/action/ActionShape.h>
#include <cov/motion/Footprint.h>
#include <cov/util/VectorPath.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace cov {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 10.0;

// Σ σ·h²/(πR²): the footprint integral of the patch's σ (before renormalising).
double patchIntegral(const CoveragePatch& p, double h = 1.0) {
  return std::accumulate(p.increments.begin(), p.increments.end(), 0.0) * h * h / (kPi * kR * kR);
}

// Covers (Λ = Λ*) every cell whose centre has x < xSplit.
void coverLeftOf(CoverageMap& m, double xSplit) {
  const Domain& d = m.domain();
  for (int cy = 0; cy < d.sizeY(); ++cy)
    for (int cx = 0; cx < d.sizeX(); ++cx)
      if (d.cellCentre(cx, cy).x() < xSplit) m.addAt(d.linearIndex(cx, cy), d.target(0));
}

// An uneven map on a 60×60 domain with Φ = 0.5, Λ* = 50: three deposits, then some decay.
CoverageMap unevenMap(std::shared_ptr<Domain> d) {
  d->setPhi(0.5);
  CoverageMap m = test::paperMap(d);
  CoveragePatch sigma;
  for (const Vec2& p : {Vec2(20.3, 25.1), Vec2(31.7, 30.2), Vec2(26.0, 41.9)}) {
    Footprint::evaluate(m, QuadraticShape{}, kR, p, sigma);
    for (double& v : sigma.increments) v *= 12.0;
    sigma.stamp = m.time();
    m.applyPatch(sigma);
  }
  m.advance(30.0);
  return m;
}

void expectSameIntegrals(const FootprintIntegrals& a, const FootprintIntegrals& b) {
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_NEAR(a.normaliser, b.normaliser, 1e-12);
  EXPECT_NEAR(a.weightedError, b.weightedError, 1e-12 * std::abs(b.weightedError));
  EXPECT_NEAR(a.varsigma, b.varsigma, 1e-12);
  EXPECT_NEAR(a.gradient.x(), b.gradient.x(), 1e-12 * b.gradient.norm());
  EXPECT_NEAR(a.gradient.y(), b.gradient.y(), 1e-12 * b.gradient.norm());
  EXPECT_GT(b.gradient.norm(), 1e-4);  // the comparison is not of zeros
}

TEST(Footprint, QuadraticIntegratesToOneInsideTheDomain) {
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  QuadraticShape q;
  CoveragePatch sigma;
  const auto f = Footprint::evaluate(m, q, kR, {50.0, 50.0}, sigma);
  // The discrete sum of 3(1 − ρ²)² over the 316 cells within R approximates ∫σ dμ = 1.
  EXPECT_NEAR(f.normaliser, 1.0, 0.01);
  EXPECT_NEAR(patchIntegral(sigma), f.normaliser, 1e-12);
  EXPECT_EQ(f.cells, 316);  // centres (i + 0.5, j + 0.5) with i² + j² terms within 10
}

TEST(Footprint, DiskHalfOutsideTheDomainIsRenormalisedToOne) {
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  for (const char* name : {"quadratic", "disk"}) {
    auto shape = makeActionShape(name);
    CoveragePatch sigma;
    const auto f = Footprint::evaluate(m, *shape, kR, {0.0, 50.0}, sigma);
    EXPECT_NEAR(f.normaliser, 0.5, 0.01) << name;  // half the disk lies on D_x
    EXPECT_NEAR(patchIntegral(sigma), f.normaliser, 1e-12) << name;
    EXPECT_GE(sigma.cx0, 0) << name;  // the patch holds no cell off the grid
  }
}

TEST(Footprint, UncoveredNeighbourhoodGivesTheFullErrorAndNoGradient) {
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  QuadraticShape q;
  CoveragePatch sigma;
  const auto f = Footprint::evaluate(m, q, kR, {50.0, 50.0}, sigma);
  EXPECT_NEAR(f.weightedError, test::kPaperB * 50.0, 1e-12);  // I = B·Λ* = 0.125
  EXPECT_NEAR(f.varsigma, 1.0, 1e-12);                        // eq. (12) at Λ = 0
  EXPECT_NEAR(f.gradient.norm(), 0.0, 1e-12);                 // symmetric about p
}

TEST(Footprint, GradientPointsToAnUncoveredHalfPlaneWithTheAnalyticValue) {
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  coverLeftOf(m, 50.0);
  CoveragePatch sigma;
  // Quadratic: ∇I = B·50/(R·Z)·(2/π)·∫₀¹12(1 − ρ²)ρ² dρ = 0.0125·(2/π)·1.6 ≈ 0.012732.
  const auto fq = Footprint::evaluate(m, QuadraticShape{}, kR, {50.0, 50.0}, sigma);
  EXPECT_NEAR(fq.gradient.x(), 0.0125 * 3.2 / kPi, 0.03 * 0.012732);
  EXPECT_NEAR(fq.gradient.y(), 0.0, 1e-9);
  EXPECT_NEAR(fq.varsigma, 0.5, 0.01);
  // Disk: only the rim moves, ∇I = (1/πR²)∮ B·50·n ds over the right half = B·100/(πR).
  const auto fd = Footprint::evaluate(m, DiskShape{}, kR, {50.0, 50.0}, sigma);
  EXPECT_NEAR(fd.gradient.x(), test::kPaperB * 100.0 / (kPi * kR), 0.03 * 0.0079577);
  EXPECT_NEAR(fd.gradient.y(), 0.0, 1e-9);
}

TEST(Footprint, OffTheGridThereIsNothingToAct) {
  auto d = test::squareDomain(100, 100, 50.0);
  CoverageMap m = test::paperMap(d);
  CoveragePatch sigma;
  const auto f = Footprint::evaluate(m, QuadraticShape{}, kR, {-20.0, 50.0}, sigma);
  EXPECT_EQ(f.cells, 0);
  EXPECT_DOUBLE_EQ(f.normaliser, 0.0);
  EXPECT_TRUE(sigma.empty());
}

TEST(Footprint, CellsOutsideTheMaskTakeNoAction) {
  auto d = test::squareDomain(30, 30, 50.0);
  for (int cy = 0; cy < 30; ++cy) d->setInside(15, cy, false);
  CoverageMap m = test::paperMap(d);
  CoveragePatch sigma;
  const auto f = Footprint::evaluate(m, QuadraticShape{}, kR, {15.5, 15.5}, sigma);
  EXPECT_EQ(sigma.at(15 - sigma.cx0, 15 - sigma.cy0), 0.0);
  EXPECT_GT(sigma.at(14 - sigma.cx0, 15 - sigma.cy0), 0.0);
  EXPECT_NEAR(patchIntegral(sigma), f.normaliser, 1e-12);
  // 317 lattice points within R of a cell centre; the masked column held 21 of them.
  EXPECT_EQ(f.cells, 317 - 21);
}

TEST(Footprint, UniformFieldsAndAFullMaskGiveTheSameIntegralsAsTheCellByCellSums) {
  // Φ = 0.5, Λ* = 50 on both domains; on the second, Λ* = 20 at one corner cell far from
  // every footprint below, so that it takes the cell-by-cell path (Φ and Λ* read per cell)
  // while the first factors them out of its sums. Same map, same integrals.
  cv::Mat img(60, 60, CV_8U, cv::Scalar(255));
  img.at<std::uint8_t>(0, 0) = 0;  // image row 0 is the top: cell (0, 59)
  const std::string path = std::string(COV_TEST_TMP_DIR) + "/footprint_target.png";
  ASSERT_TRUE(cv::imwrite(path, img));
  auto general = test::squareDomain(60, 60, 50.0);
  general->loadTargetPng(path, 20.0, 50.0);
  // And a third with one far cell outside D_x: the mask is then read per cell.
  auto masked = test::squareDomain(60, 60, 50.0);
  masked->setInside(59, 0, false);
  const CoverageMap mu = unevenMap(test::squareDomain(60, 60, 50.0));
  const CoverageMap mg = unevenMap(general);
  const CoverageMap mm = unevenMap(masked);
  ASSERT_TRUE(mu.domain().uniformFields());
  ASSERT_FALSE(mg.domain().uniformFields());
  ASSERT_LT(mm.domain().insideCount(), mm.domain().cellCount());
  ASSERT_DOUBLE_EQ(general->target(general->linearIndex(0, 59)), 20.0);
  CoveragePatch sigma;
  for (const Vec2& p : {Vec2(25.0, 30.0), Vec2(33.3, 28.8), Vec2(40.5, 20.0)}) {
    for (const char* name : {"quadratic", "disk"}) {
      SCOPED_TRACE(name);
      auto shape = makeActionShape(name);
      const auto b = Footprint::evaluate(mg, *shape, kR, p, sigma);
      expectSameIntegrals(Footprint::evaluate(mu, *shape, kR, p, sigma), b);
      expectSameIntegrals(Footprint::evaluate(mm, *shape, kR, p, sigma), b);
      EXPECT_GT(b.varsigma, 0.05);  // partly covered
      EXPECT_LT(b.varsigma, 0.95);
    }
  }
}

// The quadratic shape seen only through ActionShape's virtual functions: the footprint then
// evaluates σ and g per cell through them instead of its own lanes.
class OpaqueQuadratic : public ActionShape {
 public:
  std::string name() const override { return "opaque"; }
  double value(double rho2) const override { return q_.value(rho2); }
  double gradientFactor(double rho2) const override { return q_.gradientFactor(rho2); }
  double rimValue() const override { return q_.rimValue(); }

 private:
  QuadraticShape q_;
};

TEST(Footprint, QuadraticLanesAgreeWithTheShapesOwnFunctions) {
  const CoverageMap m = unevenMap(test::squareDomain(60, 60, 50.0));
  CoveragePatch a, b;
  for (const Vec2& p : {Vec2(25.0, 30.0), Vec2(33.3, 28.8), Vec2(3.0, 57.2)}) {
    SCOPED_TRACE(p.transpose());
    expectSameIntegrals(Footprint::evaluate(m, QuadraticShape{}, kR, p, a),
                        Footprint::evaluate(m, OpaqueQuadratic{}, kR, p, b));
    ASSERT_EQ(a.increments.size(), b.increments.size());
    for (std::size_t i = 0; i < a.increments.size(); ++i)
      EXPECT_DOUBLE_EQ(a.increments[i], b.increments[i]) << i;
  }
}

TEST(Footprint, BothVectorPathsGiveTheSameIntegralsAndDeposits) {
  if (vectorPath() != VectorPath::avx2) GTEST_SKIP() << "no AVX2 path on this CPU";
  const CoverageMap m = unevenMap(test::squareDomain(60, 60, 50.0));
  for (const char* name : {"quadratic", "disk"}) {
    auto shape = makeActionShape(name);
    for (const Vec2& p : {Vec2(25.0, 30.0), Vec2(33.3, 28.8), Vec2(3.0, 57.2)}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(p.x()));
      CoveragePatch wide, narrow;
      CoverageMap mw = m, mn = m;
      const auto fw = Footprint::evaluate(m, *shape, kR, p, wide);
      setVectorPath(VectorPath::baseline);
      const auto fn = Footprint::evaluate(m, *shape, kR, p, narrow);
      mn.applyPatch(narrow);
      setVectorPath(VectorPath::avx2);
      mw.applyPatch(wide);
      expectSameIntegrals(fw, fn);
      EXPECT_NEAR(mw.squaredError(), mn.squaredError(), 1e-12 * mn.squaredError());
      EXPECT_NEAR(mw.squaredError(), mw.squaredErrorExact(), 1e-9 * mw.squaredError());
      for (std::size_t i = 0; i < m.domain().cellCount(); ++i)
        ASSERT_NEAR(mw.value(i), mn.value(i), 1e-12) << i;
    }
  }
}

}  // namespace
}  // namespace cov
