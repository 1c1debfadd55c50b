#include <cov/metrics/Metrics.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cov {

double quantile(std::vector<double>& values, double p) {
  if (values.empty()) throw std::invalid_argument("quantile(): no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile(): p outside [0, 1]");
  const double pos = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(lo);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double a = values[lo];
  if (frac == 0.0 || lo + 1 >= values.size()) return a;
  // The next order statistic is the minimum of the upper part.
  const double b = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1,
                                     values.end());
  return a + frac * (b - a);
}

BoxStats coverageDistribution(const CoverageMap& map) {
  std::vector<double> v = map.insideValues();
  BoxStats b;
  if (v.empty()) return b;
  b.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  b.min = *std::min_element(v.begin(), v.end());
  b.max = *std::max_element(v.begin(), v.end());
  b.q1 = quantile(v, 0.25);
  b.median = quantile(v, 0.5);
  b.q3 = quantile(v, 0.75);
  return b;
}

void MetricsTracker::start(const CoverageMap& map, std::size_t expectedSamples) {
  samples_.clear();
  samples_.reserve(expectedSamples);
  integral_ = 0.0;
  startTime_ = map.time();
  MetricsSample s;
  s.time = map.time();
  s.error = map.squaredError();
  s.rmsError = map.rmsError();
  s.meanError = s.rmsError;  // the limit of (1/t)∫ê as t → 0
  samples_.push_back(s);
}

const MetricsSample& MetricsTracker::record(const CoverageMap& map, double meanPower,
                                            int objectives) {
  if (samples_.empty()) throw std::logic_error("MetricsTracker::record() before start()");
  const MetricsSample& prev = samples_.back();
  MetricsSample s;
  s.time = map.time();
  s.error = map.squaredError();
  s.rmsError = map.rmsError();
  integral_ += 0.5 * (prev.rmsError + s.rmsError) * (s.time - prev.time);  // eq. (18)
  const double span = s.time - startTime_;
  s.meanError = span > 0.0 ? integral_ / span : s.rmsError;
  s.meanPower = meanPower;
  s.objectives = objectives;
  samples_.push_back(s);
  return samples_.back();
}

}  // namespace cov
