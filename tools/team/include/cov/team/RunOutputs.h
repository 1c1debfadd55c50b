#pragma once

#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <string>

namespace cov::team {

/// Writes what cov-run writes for a single run, from a RunResult (report::summariseRun and
/// the report writers): summary.json, timeseries.csv, boxplot.csv, fig2.png (when `plots`),
/// plus metrics.csv: every sample at full precision (t, rms_error, error, mean_error,
/// mean_power, objectives), for exact comparisons.
void writeRunOutputs(const std::string& dir, const Scenario& scenario, const report::RunResult& run,
                     bool plots);

/// metrics.csv alone (%.17g).
void writeMetricsCsv(const std::string& path, const report::RunResult& run);

}  // namespace cov::team
