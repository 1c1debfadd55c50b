#include <cov/metrics/Metrics.h>
#include <cov/metrics/SampleReservoir.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

#include <algorithm>
#include <cmath>

namespace cov {
namespace {

TEST(Metrics, QuantilesInterpolateBetweenOrderStatistics) {
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  std::vector<double> empty;
  EXPECT_THROW(quantile(empty, 0.5), std::invalid_argument);
}

// min, q1, median, q3, max and mean, in that order.
void expectBox(const BoxStats& b, const std::vector<double>& want) {
  const double got[6] = {b.min, b.q1, b.median, b.q3, b.max, b.mean};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(got[k], want[static_cast<std::size_t>(k)]) << k;
}

TEST(Metrics, CoverageDistributionOfAKnownMap) {
  auto d = test::squareDomain(5, 1, 50.0);
  CoverageMap m = test::paperMap(d);
  m.setValues({10, 20, 30, 40, 50}, 0.0);
  expectBox(coverageDistribution(m), {10, 20, 30, 40, 50, 30});
}

TEST(Metrics, CoverageDistributionInterpolatesAndSkipsCellsOutsideTheDomain) {
  auto d = test::squareDomain(7, 1, 50.0);
  d->setInside(0, 0, false);  // the 70 below is not part of D_x
  CoverageMap m = test::paperMap(d);
  m.setValues({70, 10, 60, 20, 50, 30, 40}, 0.0);
  // Sorted: 10 20 30 40 50 60; positions p·5 = 1.25, 2.5, 3.75 fall between order statistics.
  DistributionScratch scratch;
  for (int call = 0; call < 2; ++call)  // the buffer is reused, the result the same
    expectBox(coverageDistribution(m, scratch), {10, 22.5, 35, 47.5, 60, 35});
  EXPECT_EQ(scratch.values.size(), 6u);
}

TEST(Metrics, CoverageDistributionEqualsTheQuantilesOfItsValues) {
  // A spread map, one with ties and one piled up at 0 (every value in one bin).
  auto d = test::squareDomain(37, 29, 50.0);
  CoverageMap m = test::paperMap(d);
  std::vector<double> values(d->cellCount());
  for (int kind = 0; kind < 3; ++kind) {
    SCOPED_TRACE(kind);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double x = std::fmod(static_cast<double>(i) * 7.31, 53.0);
      values[i] = kind == 0 ? x : kind == 1 ? std::floor(x / 10.0) * 10.0 : (i % 50 ? 0.0 : x);
    }
    m.setValues(values, 0.0);
    DistributionScratch scratch;
    const BoxStats b = coverageDistribution(m, scratch);
    std::vector<double> v = m.insideValues();
    EXPECT_EQ(b.q1, quantile(v, 0.25));
    EXPECT_EQ(b.median, quantile(v, 0.5));
    EXPECT_EQ(b.q3, quantile(v, 0.75));
    EXPECT_EQ(b.min, *std::min_element(v.begin(), v.end()));
    EXPECT_EQ(b.max, *std::max_element(v.begin(), v.end()));
  }
}

TEST(MetricsTracker, IntegratedErrorIsTheTimeMeanOfTheRmsError) {
  // The same figures whether the tracker keeps every sample or the last one alone.
  for (const auto history : {MetricsTracker::History::kAll, MetricsTracker::History::kLast}) {
    const bool all = history == MetricsTracker::History::kAll;
    SCOPED_TRACE(all ? "all" : "last");
    auto d = test::squareDomain(1, 1, 50.0);
    CoverageMap m = test::paperMap(d);
    MetricsTracker t;
    t.start(m, 3, history);
    EXPECT_DOUBLE_EQ(t.last().rmsError, 50.0);
    m.advance(1.0);
    m.addAt(0, 40.0);  // Λ = 40 at t = 1: ê = 10
    t.record(m, 123.0, 2);
    EXPECT_NEAR(t.last().rmsError, 10.0, 1e-9);
    EXPECT_NEAR(t.last().meanError, 30.0, 1e-9);  // (50 + 10)/2 over one unit
    EXPECT_DOUBLE_EQ(t.last().meanPower, 123.0);
    EXPECT_EQ(t.last().objectives, 2);
    m.advance(1.0);  // Λ decays to 40·e^{−1/200}
    t.record(m, 0.0, 0);
    const double e2 = 50.0 - 40.0 * std::exp(-1.0 / 200.0);  // 10.199501
    EXPECT_NEAR(t.last().rmsError, e2, 1e-9);
    EXPECT_NEAR(t.last().meanError, (30.0 + 0.5 * (10.0 + e2)) / 2.0, 1e-9);
    EXPECT_DOUBLE_EQ(t.last().time, 2.0);
    EXPECT_EQ(t.samples().size(), all ? 3u : 1u);
  }
}

TEST(SampleReservoir, QuantilesAreExactUpToItsCapacityThenOfAUniformSample) {
  SampleReservoir r(4);
  EXPECT_EQ(r.quantile(0.5), 0.0);  // empty
  for (double x : {4.0, 1.0, 3.0}) r.add(x);
  EXPECT_DOUBLE_EQ(r.quantile(0.5), 3.0);
  r.add(2.0);
  EXPECT_DOUBLE_EQ(r.quantile(0.5), 2.5);  // 1 2 3 4, as quantile() gives
  EXPECT_EQ(r.seen(), 4u);
  EXPECT_EQ(r.kept(), 4u);
  // Past the capacity it keeps 4 of the values seen (none other), and counts all.
  for (int i = 0; i < 1000; ++i) r.add(100.0 + i);
  EXPECT_EQ(r.seen(), 1004u);
  EXPECT_EQ(r.kept(), 4u);
  EXPECT_GE(r.quantile(0.0), 1.0);
  EXPECT_LE(r.quantile(1.0), 1099.0);
  // A uniform sample: of 100 000 values 0..99 999 in a reservoir of 1000, the median is
  // near 50 000 (its standard deviation is about 1600) and the 99th percentile near 99 000.
  SampleReservoir big(1000);
  for (int i = 0; i < 100000; ++i) big.add(i);
  EXPECT_NEAR(big.quantile(0.5), 50000.0, 8000.0);
  EXPECT_NEAR(big.quantile(0.99), 99000.0, 1500.0);
}

}  // namespace
}  // namespace cov
