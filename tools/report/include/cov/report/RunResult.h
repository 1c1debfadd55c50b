#pragma once

#include <cov/metrics/Metrics.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace cov::report {

/// The distribution of Λ over D_x at one instant (for box plots and the Λ quantile columns).
struct DistributionSample {
  double time{0.0};
  BoxStats box;
};

/// What one run of a mission leaves for the reports, whoever ran it (cov-run in-process, the
/// LCM team through cov-sim's metrics, or cov-analyze from a log).
struct RunResult {
  std::uint64_t seed{0};
  std::string power;                             //!< "variable" or the constant, e.g. "500"
  std::vector<MetricsSample> samples;            //!< every step, from t = 0
  std::vector<DistributionSample> distribution;  //!< at the sampling times
  std::vector<double> pathLengths;               //!< per agent [units]
  double wallSeconds{0.0};
  /// Samples that never arrived and were interpolated (a lossy LCM run); 0 in-process.
  std::int64_t metricsMissing{0};
  /// Agent-steps with a body overlapping an occupied cell (docs/MODEL.md §10): 0.
  std::int64_t obstacleIncursions{0};
  /// The smallest distance between any two agents over the run (Mission::minSeparation);
  /// NaN when the run did not measure it, +infinity for one agent [units].
  double minSeparation{std::numeric_limits<double>::quiet_NaN()};
  std::int64_t avoidanceActiveSteps{0};  //!< agent-steps the safety filter changed
  std::int64_t agentSteps{0};            //!< agents × steps of the run
};

}  // namespace cov::report
