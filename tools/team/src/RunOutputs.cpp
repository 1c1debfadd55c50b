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
  // The box-plot times of cov-run.
  std::vector<double> boxTimes;
  for (double x : {0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0})
    boxTimes.push_back(std::round(x * scenario.duration * 10.0) / 10.0);
  report::writeBoxCsv(dir + "/boxplot.csv", s, boxTimes);
  writeMetricsCsv(dir + "/metrics.csv", run);
  if (plots) {
    const double target = scenario.target.png.empty() ? scenario.target.value : scenario.target.hi;
    const std::string label = s.power == "variable" ? "variable" : "K=" + s.power;
    const report::PlotResult p =
        report::plotFig2(dir, "timeseries.csv", "boxplot.csv", target,
                         scenario.name + ": " + label + " power, 1 run (LCM team)", "fig2");
    if (!p.ok) std::cerr << "warning: picture " << p.png << " not made: " << p.message << "\n";
  }
}

}  // namespace cov::team
