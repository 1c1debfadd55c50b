#include <cov/metrics/Metrics.h>
#include <cov/metrics/SampleReservoir.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
  const double b =
      *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return a + frac * (b - a);
}

double SampleReservoir::quantile(double p) const {
  if (kept_.empty()) return 0.0;
  std::vector<double> v = kept_;  // cov::quantile reorders its values
  return cov::quantile(v, p);
}

BoxStats coverageDistribution(const CoverageMap& map) {
  DistributionScratch scratch;
  return coverageDistribution(map, scratch);
}

namespace {
// Exact order statistics of v at several ranks, by binning instead of selecting: one pass
// bins v by value into kBins bins over [min, max] (the bin of x is monotone in x, so bin
// order is value order), a prefix sum over the bins names the bin of each rank, a second
// pass gathers the values of those bins only, and those few are sorted. Two passes over v
// and a sort of ~(ranks·n/kBins) values, against ~2n branchy comparisons per selection.
// A distribution piled into one bin (e.g. an uncovered map) still works: its bin is just
// large.
class OrderStatistics {
 public:
  static constexpr std::size_t kBins = 1024;

  OrderStatistics(const std::vector<double>& v, double lo, double hi, const std::size_t* ranks,
                  std::size_t count, std::vector<double>& gathered)
      : lo_(lo), scale_(hi > lo ? static_cast<double>(kBins) / (hi - lo) : 0.0) {
    counts_.fill(0);
    for (const double x : v) ++counts_[bin(x)];
    // before_[b]: values in bins < b.
    std::size_t sum = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      before_[b] = sum;
      sum += counts_[b];
    }
    wanted_.fill(0);
    for (std::size_t k = 0; k < count; ++k) wanted_[binOfRank(ranks[k])] = 1;
    gathered.clear();
    for (const double x : v)
      if (wanted_[bin(x)]) gathered.push_back(x);
    std::sort(gathered.begin(), gathered.end());
    // firstGathered_[b]: where bin b's values start in `gathered` (sorted: bins in order).
    std::size_t at = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      firstGathered_[b] = at;
      if (wanted_[b]) at += counts_[b];
    }
    gathered_ = &gathered;
  }

  /// The value of rank r (0-based) in sorted order; r must be one of the ranks given.
  double at(std::size_t r) const {
    const std::size_t b = binOfRank(r);
    return (*gathered_)[firstGathered_[b] + (r - before_[b])];
  }

 private:
  std::size_t bin(double x) const {
    const auto b = static_cast<std::size_t>((x - lo_) * scale_);
    return b < kBins ? b : kBins - 1;  // x = max lands on kBins
  }
  std::size_t binOfRank(std::size_t r) const {
    // The last bin whose first rank is ≤ r (bins are few: a binary search).
    const auto it = std::upper_bound(before_.begin(), before_.end(), r);
    std::size_t b = static_cast<std::size_t>(it - before_.begin()) - 1;
    while (counts_[b] == 0) --b;  // empty bins share their first rank with the next
    return b;
  }

  double lo_, scale_;
  std::array<std::size_t, kBins> counts_{}, before_{}, firstGathered_{};
  std::array<std::uint8_t, kBins> wanted_{};
  const std::vector<double>* gathered_{nullptr};
};
}  // namespace

BoxStats coverageDistribution(const CoverageMap& map, DistributionScratch& scratch) {
  const Domain& d = map.domain();
  std::vector<double>& v = scratch.values;
  v.clear();
  BoxStats b;
  double sum = 0.0;
  for (std::size_t i = 0; i < d.cellCount(); ++i) {
    if (!d.inside(i)) continue;
    v.push_back(map.value(i));
    sum += v.back();
  }
  if (v.empty()) return b;
  const std::size_t n = v.size();
  b.mean = sum / static_cast<double>(n);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  b.min = *lo;
  b.max = *hi;
  // The quartiles as quantile() gives them: the order statistics either side of p·(n − 1).
  const double ps[3] = {0.25, 0.5, 0.75};
  std::size_t ranks[6];
  for (int k = 0; k < 3; ++k) {
    const auto r = static_cast<std::size_t>(std::floor(ps[k] * static_cast<double>(n - 1)));
    ranks[2 * k] = r;
    ranks[2 * k + 1] = std::min(r + 1, n - 1);
  }
  const OrderStatistics os(v, b.min, b.max, ranks, 6, scratch.gathered);
  double* out[3] = {&b.q1, &b.median, &b.q3};
  for (int k = 0; k < 3; ++k) {
    const double pos = ps[k] * static_cast<double>(n - 1);
    const double frac = pos - static_cast<double>(ranks[2 * k]);
    const double a = os.at(ranks[2 * k]);
    *out[k] = frac == 0.0 ? a : a + frac * (os.at(ranks[2 * k + 1]) - a);
  }
  return b;
}

void MetricsTracker::start(const CoverageMap& map, std::size_t expectedSamples, History history) {
  history_ = history;
  samples_.clear();
  if (history_ == History::kAll) samples_.reserve(expectedSamples);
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
  if (history_ == History::kLast)
    samples_.back() = s;
  else
    samples_.push_back(s);
  return samples_.back();
}

}  // namespace cov
