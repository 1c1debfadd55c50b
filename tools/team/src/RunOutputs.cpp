#include <cov/report/OutputFiles.h>
#include <cov/report/Plots.h>
#include <cov/report/Summary.h>
#include <cov/team/RunOutputs.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace cov::team {

void writeMetricsCsv(const std::string& path, const report::RunResult& run) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  std::fputs("t,rms_error,error,mean_error,mean_power,objectives\n", f);
  for (const MetricsSample& s : run.samples)
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", s.time, s.rmsError, s.error, s.meanError,
                 s.meanPower, s.objectives);
  if (std::fclose(f) != 0) throw std::runtime_error("error writing '" + path + "'");
}

void writeRunOutputs(const std::string& dir, const Scenario& scenario, const report::RunResult& run,
                     bool plots) {
  std::filesystem::create_directories(dir);
  const report::SettingSummary s = report::summariseRun(run);
  report::writeSummaryJson(dir + "/summary.json", scenario.name, {run.seed}, {s});
  report::writeTimeseriesCsv(dir + "/timeseries.csv", s);
  report::writeBoxCsv(dir + "/boxplot.csv", s, report::boxPlotTimes(scenario.duration));
  writeMetricsCsv(dir + "/metrics.csv", run);
  if (plots) {
    report::warnIfNotMade(
        report::plotFig2(
            dir, "timeseries.csv", "boxplot.csv", report::pictureTarget(scenario),
            scenario.name + ": " + report::settingTitle(s.power) + " power, 1 run (LCM team)",
            "fig2"),
        std::cerr);
  }
}

}  // namespace cov::team
