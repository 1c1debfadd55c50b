#pragma once

#include <cov/mission/Mission.h>
#include <cov/report/RunResult.h>
#include <cov/report/Summary.h>
#include <cov/report/TextFile.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cov::run {

/// What to run and where the outputs go.
struct ExperimentOptions {
  std::vector<std::uint64_t> seeds;  //!< one seed: a single run with its trajectory and maps
  int jobs{1};                       //!< parallel runs
  std::string outDir;
  double sampleEvery{5.0};            //!< Λ quantiles and time-series rows [time units]
  std::vector<double> snapshotTimes;  //!< Fig. 1 maps (single run); empty: 1..100 % of duration
  bool plots{true};
  bool progress{true};
  /// "library": the Mission class; "memq": the LCM node classes (cov-sim, cov-coordinator,
  /// cov-agent) in this process over memq://, which must give the same numbers.
  std::string transport{"library"};
};

/// The power settings of a scenario: its [compare] list, or the classes' own law.
std::vector<std::optional<PowerParams>> powerSettings(const Scenario& scenario);

/// Extra recording for a single run: the trajectory, the motion parts and the Fig. 1 maps.
class SingleRunRecorder {
 public:
  SingleRunRecorder(std::string dir, std::string suffix, std::vector<double> snapshotTimes);
  void start(const Mission& m);
  /// Called after each step with the positions the step started from.
  void afterStep(const Mission& m, const std::vector<Vec2>& startPositions);
  /// Writes the rest of the files. @throw std::runtime_error when a write failed.
  void finish();
  /// The snapshot stems written so far (relative to dir).
  const std::vector<std::string>& snapshots() const { return stems_; }

 private:
  void snapshot(const Mission& m);

  std::string dir_;
  std::string suffix_;
  std::vector<double> times_;
  std::size_t nextSnapshot_{0};
  std::vector<std::string> stems_;
  std::unique_ptr<report::TextFile> trajectory_, motion_;

 public:
  ~SingleRunRecorder();
  SingleRunRecorder(const SingleRunRecorder&) = delete;
  SingleRunRecorder& operator=(const SingleRunRecorder&) = delete;
};

/// One mission from start to end, with the Λ distribution every `sampleEvery`.
report::RunResult runMission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
                             std::uint64_t seed, const std::optional<PowerParams>& power,
                             double sampleEvery, SingleRunRecorder* recorder = nullptr);

/// Runs every setting on every seed (in parallel) and writes summary.json, the time series
/// and the pictures into options.outDir. Returns the summaries in setting order.
std::vector<report::SettingSummary> runExperiment(const Scenario& scenario,
                                                  const ExperimentOptions& options);

}  // namespace cov::run
