#include <cov/core/CoverageMap.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <cmath>
#include <type_traits>
#include <utility>

namespace cov {
namespace {

using test::kPaperA;
using test::kPaperB;

CoveragePatch patchAt(int cx, int cy, double value, double stamp) {
  CoveragePatch p;
  p.reset(cx, cy, 1, 1);
  p.at(0, 0) = value;
  p.stamp = stamp;
  return p;
}

TEST(CoverageMap, StartsUncoveredWithTheFullError) {
  auto d = test::squareDomain(10, 10, 50.0);
  CoverageMap m = test::paperMap(d);
  EXPECT_DOUBLE_EQ(m.time(), 0.0);
  EXPECT_DOUBLE_EQ(m.value(3, 4), 0.0);
  // e = ∫Φ Λ*² dx = 100 cells · 2500; ê = Λ* for an uncovered map.
  EXPECT_DOUBLE_EQ(m.squaredError(), 100 * 2500.0);
  EXPECT_DOUBLE_EQ(m.rmsError(), 50.0);
}

TEST(CoverageMap, RejectsUnstableDecay) {
  auto d = test::squareDomain(10, 10);
  EXPECT_THROW(CoverageMap(d, 0.0, kPaperB), std::invalid_argument);
  EXPECT_THROW(CoverageMap(d, 0.01, kPaperB), std::invalid_argument);
}

TEST(CoverageMap, ExactStepMatchesTheClosedFormForAStationaryAgent) {
  // A constant action α on one cell: Λ(t) = Λ0 e^{At} + (Bα/−A)(1 − e^{At}) with Λ0 = 0.
  auto d = test::squareDomain(5, 5);
  CoverageMap m = test::paperMap(d);
  const double alpha = 800.0, dt = 0.1;
  for (int k = 0; k < 3000; ++k) {  // t = 300
    const double inc = alpha * m.depositGain(dt);
    m.advance(dt);
    m.applyPatch(patchAt(2, 2, inc, m.time()));
  }
  const double t = 300.0;
  const double expected = (kPaperB * alpha / -kPaperA) * (1.0 - std::exp(kPaperA * t));
  EXPECT_NEAR(m.time(), t, 1e-9);
  EXPECT_NEAR(m.value(2, 2), expected, 1e-9 * expected);  // ≈ 311.0
  EXPECT_DOUBLE_EQ(m.value(1, 2), 0.0);
}

TEST(CoverageMap, DecayIsExponentialAndSurvivesRenormalisation) {
  auto d = test::squareDomain(4, 4);
  CoverageMap m = test::paperMap(d);
  m.applyPatch(patchAt(1, 1, 100.0, 0.0));
  // 3000 time units: the scale passes kRenormaliseBelow (at ≈ 1381) twice.
  for (int k = 0; k < 3000; ++k) m.advance(1.0);
  EXPECT_NEAR(m.value(1, 1), 100.0 * std::exp(kPaperA * 3000.0), 1e-12);
  EXPECT_NEAR(m.squaredError(), m.squaredErrorExact(), 1e-9 * m.squaredErrorExact());
}

TEST(CoverageMap, DepositsCommute) {
  auto d = test::squareDomain(6, 6);
  CoverageMap a = test::paperMap(d), b = test::paperMap(d);
  CoveragePatch p1, p2;
  p1.reset(0, 0, 3, 3);
  p2.reset(2, 1, 3, 2);
  for (double& v : p1.increments) v = 1.5;
  for (std::size_t i = 0; i < p2.increments.size(); ++i) p2.increments[i] = 0.25 * double(i);
  a.advance(0.1);
  b.advance(0.1);
  p1.stamp = p2.stamp = 0.1;
  a.applyPatch(p1);
  a.applyPatch(p2);
  b.applyPatch(p2);
  b.applyPatch(p1);
  for (int cy = 0; cy < 6; ++cy)
    for (int cx = 0; cx < 6; ++cx) EXPECT_DOUBLE_EQ(a.value(cx, cy), b.value(cx, cy));
  EXPECT_DOUBLE_EQ(a.value(2, 1), 1.5 + 0.0);  // p2's first increment is 0
  EXPECT_DOUBLE_EQ(a.value(3, 2), 0.25 * 4);   // only p2: its (1, 1) entry
  EXPECT_NEAR(a.squaredError(), b.squaredError(), 1e-9);
}

TEST(CoverageMap, LatePatchWithItsAgeEqualsTheOnTimeResult) {
  auto d = test::squareDomain(3, 3);
  CoverageMap onTime = test::paperMap(d), late = test::paperMap(d);
  for (int k = 0; k < 10; ++k) {
    onTime.advance(0.5);
    late.advance(0.5);
  }
  onTime.applyPatch(patchAt(1, 1, 40.0, onTime.time()));  // deposited at t = 5
  for (int k = 0; k < 7; ++k) {
    onTime.advance(0.5);
    late.advance(0.5);
  }
  late.applyPatch(patchAt(1, 1, 40.0, 5.0));  // arrives at t = 8.5, stamped 5
  EXPECT_NEAR(late.value(1, 1), onTime.value(1, 1), 1e-12);
  EXPECT_NEAR(late.value(1, 1), 40.0 * std::exp(kPaperA * 3.5), 1e-12);
}

TEST(CoverageMap, PatchSkipsCellsOffTheGridAndOutsideTheMask) {
  auto d = test::squareDomain(4, 4);
  d->setInside(0, 0, false);
  CoverageMap m = test::paperMap(d);
  CoveragePatch p;
  p.reset(-2, -2, 4, 4);  // covers cells (−2..1, −2..1): on the grid only (0..1, 0..1)
  for (double& v : p.increments) v = 10.0;
  m.applyPatch(p);
  EXPECT_DOUBLE_EQ(m.value(0, 0), 0.0);  // outside D_x
  EXPECT_DOUBLE_EQ(m.value(1, 0), 10.0);
  EXPECT_DOUBLE_EQ(m.value(1, 1), 10.0);
  EXPECT_DOUBLE_EQ(m.value(2, 2), 0.0);
  // 15 inside cells; three at 10: e = 12·2500 + 3·1600.
  EXPECT_NEAR(m.squaredError(), 12 * 2500.0 + 3 * 1600.0, 1e-9);
  EXPECT_NEAR(m.squaredErrorExact(), m.squaredError(), 1e-9);
}

TEST(CoverageMap, RunningErrorMatchesTheCellByCellSum) {
  auto d = test::squareDomain(20, 20, 50.0);
  CoverageMap m = test::paperMap(d);
  CoveragePatch p;
  for (int k = 0; k < 500; ++k) {
    m.advance(0.1);
    p.reset(k % 17, (3 * k) % 13, 5, 5);
    for (std::size_t i = 0; i < p.increments.size(); ++i) p.increments[i] = 0.5 + 0.01 * double(i);
    p.stamp = m.time();
    m.applyPatch(p);
  }
  EXPECT_NEAR(m.squaredError(), m.squaredErrorExact(), 1e-9 * m.squaredErrorExact());
}

TEST(CoverageMap, SetValuesRoundTripsAndZeroesOutsideCells) {
  auto d = test::squareDomain(3, 2);
  d->setInside(2, 1, false);
  CoverageMap m = test::paperMap(d);
  std::vector<double> v{1, 2, 3, 4, 5, 6};
  m.setValues(v, 12.5);
  EXPECT_DOUBLE_EQ(m.time(), 12.5);
  std::vector<double> back;
  m.copyValues(back);
  EXPECT_EQ(back, (std::vector<double>{1, 2, 3, 4, 5, 0}));
  EXPECT_THROW(m.setValues({1, 2}, 0.0), std::invalid_argument);
}

TEST(CoverageMap, DepositGainIsTheIntegralOfTheDecayingInput) {
  auto d = test::squareDomain(2, 2);
  CoverageMap m = test::paperMap(d);
  // (B/−A)(1 − e^{A dt}) = 0.5·(1 − e^{−0.0005}) for dt = 0.1; ≈ B·dt for small dt.
  EXPECT_NEAR(m.depositGain(0.1), 0.5 * (1.0 - std::exp(-0.0005)), 1e-15);
  EXPECT_NEAR(m.depositGain(0.1), kPaperB * 0.1, 1e-7);
}

}  // namespace
}  // namespace cov

namespace cov {
namespace {
TEST(CoverageMap, AdvanceToKeepsStepTimesExactAndRefusesThePast) {
  auto d = test::squareDomain(2, 2);
  CoverageMap a = test::paperMap(d), b = test::paperMap(d);
  a.addAt(0, 10.0);
  b.addAt(0, 10.0);
  for (int k = 1; k <= 10000; ++k) {
    a.advance(0.1);
    b.advanceTo(0.1 * k);
  }
  EXPECT_NE(a.time(), 1000.0);  // 10000 additions of 0.1 drift from 1000 ...
  EXPECT_EQ(b.time(), 1000.0);  // ... 0.1·10000 does not
  EXPECT_NEAR(b.value(0), 10.0 * std::exp(test::kPaperA * 1000.0), 1e-12);
  EXPECT_THROW(b.advanceTo(999.0), std::invalid_argument);
}
static_assert(std::is_nothrow_move_constructible_v<CoverageMap> &&
                  std::is_nothrow_move_assignable_v<CoverageMap>,
              "a CoverageMap moves without copying its cells");

// A map with a deposit, aged: Λ(1, 1) = 100·e^{A·10}, the scale s below 1.
CoverageMap agedMap(const std::shared_ptr<const Domain>& d) {
  CoverageMap m = test::paperMap(d);
  m.applyPatch(patchAt(1, 1, 100.0, 0.0));
  m.advance(10.0);
  return m;
}

TEST(CoverageMap, AMoveTakesTheCellsAndTheMovedFromMapCanBeAssignedAgain) {
  auto d = test::squareDomain(4, 4);
  const double v = 100.0 * std::exp(kPaperA * 10.0);       // ≈ 95.12
  const double e = 15 * 2500.0 + (50.0 - v) * (50.0 - v);  // 15 uncovered cells and (1, 1)

  CoverageMap a = agedMap(d);
  const double* cells = a.storage();
  CoverageMap b(std::move(a));
  EXPECT_EQ(b.storage(), cells);  // the same cells: nothing was copied
  EXPECT_DOUBLE_EQ(b.time(), 10.0);
  EXPECT_DOUBLE_EQ(b.value(1, 1), v);
  EXPECT_DOUBLE_EQ(b.squaredError(), e);

  CoverageMap c = test::paperMap(test::squareDomain(2, 2));
  c = std::move(b);
  EXPECT_EQ(c.storage(), cells);
  EXPECT_EQ(&c.domain(), d.get());
  EXPECT_DOUBLE_EQ(c.value(1, 1), v);
  EXPECT_DOUBLE_EQ(c.squaredError(), e);
  c.applyPatch(patchAt(2, 2, 50.0, 10.0));  // the moved-to map goes on: (2, 2) now covered
  EXPECT_DOUBLE_EQ(c.value(2, 2), 50.0);
  EXPECT_DOUBLE_EQ(c.squaredError(), e - 2500.0);

  a = c;  // a moved-from map takes a copy and works again, independent of the original
  EXPECT_NE(a.storage(), c.storage());
  a.applyPatch(patchAt(0, 0, 50.0, 10.0));
  EXPECT_DOUBLE_EQ(a.value(0, 0), 50.0);
  EXPECT_DOUBLE_EQ(c.value(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(a.squaredError(), e - 2 * 2500.0);
  EXPECT_DOUBLE_EQ(c.squaredError(), e - 2500.0);
  b = agedMap(d);  // and from a temporary
  EXPECT_DOUBLE_EQ(b.value(1, 1), v);
}

}  // namespace
}  // namespace cov
