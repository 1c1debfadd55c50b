#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Objective.h>
#include <cov/report/Summary.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <initializer_list>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace cov::report {

/// A file-system-safe label for a power setting: "variable" or "K500".
std::string settingLabel(const std::string& power);
/// A power setting as titles and settings.csv name it: "variable" or "K=500".
std::string settingTitle(const std::string& power);

/// The default outputs folder of a run named `name`: runs/<name>-<local date>-<time>.
std::string defaultOutputDir(const std::string& name);

/// Times at the given fractions of a run's `duration`, rounded to 0.1 time units.
std::vector<double> timesAtFractions(double duration, std::initializer_list<double> fractions);
/// The box-plot times of a run: 5, 10, 20, 30, 50, 70, 90 and 100 % of its duration.
std::vector<double> boxPlotTimes(double duration);

/// Λ* of a scenario's pictures (the middle of the colour scale, the dashed line of Fig. 2):
/// the uniform target, or the top of a target map's range.
double pictureTarget(const Scenario& scenario);

/// summary.json: {"scenario", "seeds", "settings": [{power, runs, steady_error, ...}]}.
/// A constant power is written as a number, the variable law as "variable".
void writeSummaryJson(const std::string& path, const std::string& scenario,
                      const std::vector<std::uint64_t>& seeds,
                      const std::vector<SettingSummary>& settings);

/// timeseries.csv of one setting, a row every `sampleEvery` time units (and the last):
/// t, rms_error, mean_error, mean_power, objectives, then the seed-mean Λ quantiles at the
/// distribution times (lambda_min, lambda_q1, lambda_median, lambda_q3, lambda_max,
/// lambda_mean), which are taken at the same times.
void writeTimeseriesCsv(const std::string& path, const SettingSummary& s);

/// The box-plot rows (t, min, q1, median, q3, max, mean) at the chosen times.
void writeBoxCsv(const std::string& path, const SettingSummary& s,
                 const std::vector<double>& times);

/// One row per setting: power, integrated_error, path_length, steady_error, mean_power_steady.
void writeSettingsCsv(const std::string& path, const std::vector<SettingSummary>& settings);

/// The agents of a coverage snapshot.
struct SnapshotAgent {
  Vec2 position;  //!< the footprint's centre (the controlled point z)
  double radius{0.0};
  double power{0.0};
  std::optional<Pose> body;  //!< a unicycle's body point p and heading θ (docs/MODEL.md §8)
};

/// The most blocks a side of a snapshot's -map.dat holds: a larger grid is drawn by blocks of
/// snapshotBlock() cells a side (10⁴ × 10⁴ cells: 500 × 500 blocks of 20 × 20).
inline constexpr int kSnapshotMaxSide = 500;
/// The side of a snapshot's block, in cells: 1 up to kSnapshotMaxSide cells a side.
int snapshotBlock(const Domain& d);

/// The data of one Fig. 1 picture, as <stem>-map.dat (one line a cell, or a block of cells on
/// a grid larger than kSnapshotMaxSide a side), -agents.csv, -objectives.csv and
/// -domain.csv in `dir`. -agents.csv has the columns body_x, body_y, theta when an agent has
/// a body (NaN for the others).
void writeSnapshot(const std::string& dir, const std::string& stem, const CoverageMap& map,
                   const std::vector<SnapshotAgent>& agents,
                   const std::vector<Objective>& objectives,
                   const std::vector<int>& assignedObjectiveIds);

/// The one-screen table of the settings.
void printSummaryTable(std::ostream& os, const std::vector<SettingSummary>& settings);

}  // namespace cov::report
