#pragma once

#include <cov/report/RunResult.h>

#include <limits>
#include <string>
#include <vector>

namespace cov::report {

/// The figures of one power setting over its runs, as summary.json reports them, and the
/// seed-mean curves the time series and plots are made of.
struct SettingSummary {
  std::string power;  //!< "variable" or the constant
  int runs{0};
  double steadyError{0.0};      //!< mean of ê over the last fifth of the run, averaged over runs
  double steadyErrorStd{0.0};   //!< its standard deviation across runs (0 for one run)
  double minError{0.0};         //!< minimum of the seed-mean ê curve
  double minErrorTime{0.0};     //!< when it is reached
  double timeToSteady{0.0};     //!< first time the seed-mean ê is within 10 % of steadyError
  double integratedError{0.0};  //!< ē at the end (eq. 18), averaged over runs
  double meanPower{0.0};        //!< time mean of the team-mean K over the whole run
  double meanPowerSteady{0.0};  //!< the same over the last 40 % (docs/MODEL.md §7)
  double pathLength{0.0};       //!< mean per agent [units]
  double wallSeconds{0.0};      //!< mean per run
  double meanObjectives{0.0};   //!< live objectives, time and run mean (docs/MODEL.md §6)
  std::int64_t metricsMissing{0};      //!< samples interpolated, summed over runs (RunResult)
  std::int64_t obstacleIncursions{0};  //!< summed over runs (RunResult)
  /// The smallest distance between two agents over every run (NaN: no run measured it)
  double minSeparation{std::numeric_limits<double>::quiet_NaN()};
  double avoidanceActiveFraction{0.0};  //!< agent-steps the safety filter changed / all

  // Seed-mean curves, one entry per step (index = step, time[0] = start).
  std::vector<double> time, rmsError, meanError, meanPowerCurve, objectives;
  // Seed-mean distribution at the sampling times.
  std::vector<DistributionSample> distribution;
};

/// Folds runs of one setting, in the order they are added (so the result does not depend on
/// which thread finished first, the caller adds them in seed order). Keeps running sums of
/// the curves, never the runs themselves: memory O(steps), whatever the number of runs.
class SettingAccumulator {
 public:
  explicit SettingAccumulator(std::string power) : power_(std::move(power)) {}
  /// @throw std::invalid_argument when a run's time grid differs from the first run's.
  void add(const RunResult& run);
  SettingSummary finish() const;

 private:
  std::string power_;
  int runs_{0};
  std::vector<double> time_, rms_, meanErr_, powerSum_, objectives_;
  std::vector<DistributionSample> dist_;
  std::vector<double> steadyPerRun_;
  double integrated_{0.0}, meanPower_{0.0}, meanPowerSteady_{0.0}, path_{0.0}, wall_{0.0},
      objMean_{0.0};
  std::int64_t metricsMissing_{0};
  std::int64_t obstacleIncursions_{0};
  double minSeparation_{std::numeric_limits<double>::quiet_NaN()};
  std::int64_t avoidanceActive_{0}, agentSteps_{0};
};

/// The summary of a single run (a one-run accumulator).
SettingSummary summariseRun(const RunResult& run);

}  // namespace cov::report
