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

#include "Shard.h"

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
  /// A part of a study of seeds 1..studySeeds (docs/cluster.md): `seeds` are the part's; its
  /// folder also gets part.json and, per setting, every run (runs*.bin) for cov-merge.
  std::optional<Shard> shard;
  std::uint64_t studySeeds{0};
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

/// What a study's files and pictures are made from besides its summaries.
struct StudyFiles {
  std::string scenario;  //!< its name, in the titles
  double duration{0.0};
  double pictureTarget{0.0};  //!< report::pictureTarget()
  int agents{0};              //!< Fig. 3's curves (a single run)
  bool single{false};         //!< one run: its maps and motion were recorded
  bool plots{true};
  std::vector<std::vector<std::string>> snapshotStems;  //!< per setting (a single run)
};

/// The file-name suffix of setting `s` of `names`: "" for one setting, else "-<label>".
std::string settingSuffix(const std::vector<std::string>& names, std::size_t s);

/// summary.json, the time series, box plots, settings.csv and the pictures of a study whose
/// settings' summaries are `out` (in setting order), run on `seeds`. cov-run and cov-merge
/// both write with it, so a merged study has the files of one run of the whole study.
void writeStudyFiles(const std::string& dir, const StudyFiles& f,
                     const std::vector<std::uint64_t>& seeds,
                     const std::vector<report::SettingSummary>& out);

/// One mission from start to end, with the Λ distribution every `sampleEvery`.
report::RunResult runMission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
                             std::uint64_t seed, const std::optional<PowerParams>& power,
                             double sampleEvery, SingleRunRecorder* recorder = nullptr);

/// Runs every setting on every seed (in parallel) and writes summary.json, the time series
/// and the pictures into options.outDir. Returns the summaries in setting order.
std::vector<report::SettingSummary> runExperiment(const Scenario& scenario,
                                                  const ExperimentOptions& options);

}  // namespace cov::run
