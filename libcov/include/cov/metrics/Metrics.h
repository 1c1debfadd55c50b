#pragma once

#include <cov/core/CoverageMap.h>

#include <vector>

namespace cov {

/// The team's figures at one instant.
struct MetricsSample {
  double time{0.0};       //!< [time units]
  double error{0.0};      //!< e, eq. (2)
  double rmsError{0.0};   //!< ê, eq. (17) as an RMS (docs/MODEL.md §2)
  double meanError{0.0};  //!< ē, eq. (18): (1/t)∫₀ᵗ ê dt (trapezoidal; ê(0) at t = 0)
  double meanPower{0.0};  //!< team mean of K_i over the step that ended here
  int objectives{0};      //!< live global objectives
};

/// Five-number summary (and mean) of a distribution: a box plot.
struct BoxStats {
  double min{0.0};
  double q1{0.0};
  double median{0.0};
  double q3{0.0};
  double max{0.0};
  double mean{0.0};
};

/// The quantile at probability p ∈ [0, 1] of `values`, linear between order statistics
/// (type 7, as R and NumPy default). Reorders `values`. @throw std::invalid_argument if empty.
double quantile(std::vector<double>& values, double p);

/// Box-plot figures of Λ over D_x, the quartiles as quantile() defines them. O(cells); not
/// for every step.
BoxStats coverageDistribution(const CoverageMap& map);
/// Buffers for coverageDistribution(): a sampler that keeps them allocates once.
struct DistributionScratch {
  std::vector<double> values;    //!< Λ over D_x, in index order, after the call
  std::vector<double> gathered;  //!< the values near the quartiles
};
/// The same with the caller's buffers.
BoxStats coverageDistribution(const CoverageMap& map, DistributionScratch& scratch);

/// Accumulates the time series of the metrics over a mission; the integral of ē is kept
/// incrementally, so a sample is O(1).
class MetricsTracker {
 public:
  /// What the tracker keeps: every sample (a study's series), or the last one alone (a
  /// process that publishes each sample and may run for days: memory O(1)).
  enum class History { kAll, kLast };

  /// Starts at the map's current state (sample 0); reserves `expectedSamples` (kAll).
  void start(const CoverageMap& map, std::size_t expectedSamples = 0,
             History history = History::kAll);
  /// Adds the sample after a step. O(1) (amortised; no allocation within the reservation,
  /// none at all with kLast).
  const MetricsSample& record(const CoverageMap& map, double meanPower, int objectives);

  /// Every sample (kAll), or the last one (kLast).
  const std::vector<MetricsSample>& samples() const { return samples_; }
  const MetricsSample& last() const { return samples_.back(); }

 private:
  History history_{History::kAll};
  std::vector<MetricsSample> samples_;
  double integral_{0.0};  // ∫ ê dt since the start
  double startTime_{0.0};
};

}  // namespace cov
