#include <cov/metrics/Metrics.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>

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

TEST(Metrics, CoverageDistributionOfAKnownMap) {
  auto d = test::squareDomain(5, 1, 50.0);
  CoverageMap m = test::paperMap(d);
  m.setValues({10, 20, 30, 40, 50}, 0.0);
  const BoxStats b = coverageDistribution(m);
  EXPECT_DOUBLE_EQ(b.min, 10);
  EXPECT_DOUBLE_EQ(b.q1, 20);
  EXPECT_DOUBLE_EQ(b.median, 30);
  EXPECT_DOUBLE_EQ(b.q3, 40);
  EXPECT_DOUBLE_EQ(b.max, 50);
  EXPECT_DOUBLE_EQ(b.mean, 30);
}

TEST(MetricsTracker, IntegratedErrorIsTheTimeMeanOfTheRmsError) {
  auto d = test::squareDomain(1, 1, 50.0);
  CoverageMap m = test::paperMap(d);
  MetricsTracker t;
  t.start(m, 3);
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
  EXPECT_EQ(t.samples().size(), 3u);
}

}  // namespace
}  // namespace cov
