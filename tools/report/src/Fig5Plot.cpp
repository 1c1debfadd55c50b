// Fig. 5: a comparison of power settings (plotFig5).
#include <cov/report/Plots.h>

#include <stdexcept>

#include "Gnuplot.h"
#include "PlotInputs.h"

namespace cov::report {

using namespace plot;  // the gnuplot module and the input checks

PlotResult plotFig5(const std::string& dir, const std::vector<std::string>& settingLabels,
                    const std::vector<std::string>& timeseriesCsvs, const std::string& settingsCsv,
                    const std::string& title) {
  const char* fn = "plotFig5()";
  if (settingLabels.empty() || timeseriesCsvs.empty())
    throw std::invalid_argument("plotFig5(): empty list of settings");
  if (settingLabels.size() != timeseriesCsvs.size())
    throw std::invalid_argument("plotFig5(): " + std::to_string(settingLabels.size()) +
                                " labels for " + std::to_string(timeseriesCsvs.size()) +
                                " time series");
  if (settingsCsv.empty()) throw std::invalid_argument("plotFig5(): empty settingsCsv");
  requireScriptable(settingLabels, fn);
  requireScriptable(timeseriesCsvs, fn);
  requireScriptable({settingsCsv, title}, fn);
  const std::string png = joinPath(dir, "fig5.png");
  std::string err;
  for (const auto& f : timeseriesCsvs) {
    CsvTable ts;
    err = readCsv(dir, f, {"t", "rms_error"}, true, ts);
    if (!err.empty()) return failure(png, std::string(fn) + ": " + err);
  }
  CsvTable settings;
  err = readCsv(dir, settingsCsv, {"power", "integrated_error", "path_length"}, true, settings);
  if (!err.empty()) return failure(png, std::string(fn) + ": " + err);

  const std::string sq = gpQuote(settingsCsv, fn);
  auto s = scriptStream();
  s << preamble("fig5", 1800, 560, fn) << "set multiplot layout 1,3 title " << gpQuote(title, fn)
    << " font \",14\" margins 0.045,0.985,0.12,0.86 spacing 0.065,0\n";

  // Left: the variable law in black and thicker, the paper's proposal against the constants.
  s << "set title 'Average absolute error over time' font ',12'\n"
    << "set xlabel 'time [units]'\nset ylabel 'ê [coverage units]'\n"
    << "set yrange [0:*]\n"
    << "set key top right opaque box\n"
    << "plot ";
  std::size_t colour = 0;
  for (std::size_t i = 0; i < timeseriesCsvs.size(); ++i) {
    const bool variable = settingLabels[i] == "variable";
    const std::string lc = variable ? "black" : kColours[colour++ % kColourCount];
    s << (i ? ", \\\n  " : "") << gpQuote(timeseriesCsvs[i], fn)
      << " using \"t\":\"rms_error\" with lines lw " << (variable ? "2.5" : "1.5") << " lc rgb '"
      << lc << "' title " << gpQuote(settingLabels[i], fn);
  }
  s << "\n";

  // Middle and right: one bar per setting, its value written on top; "variable" dark grey.
  auto bars = [&](const char* column, const char* panelTitle, const char* ylabel,
                  const char* format) {
    s << "set title '" << panelTitle << "' font ',12'\n"
      << "set xlabel 'coverage power setting'\nset ylabel '" << ylabel << "'\n"
      << "set yrange [0:*]\n"
      << "set autoscale xfix\nset offsets 0.6, 0.6, graph 0.1, 0\n"
      << "set boxwidth 0.6\nset style fill solid 0.7 border -1\n"
      << "set grid noxtics ytics\nunset key\n"
      << "plot " << sq << " using 0:\"" << column
      << "\":(strcol(\"power\") eq 'variable' ? 0x404040 : 0x1f77b4):xtic(strcol(\"power\")) "
         "with boxes lc rgb variable, \\\n"
      << "  " << sq << " using 0:\"" << column << "\":(sprintf('" << format << "', column(\""
      << column << "\"))) with labels offset 0, 0.8\n";
  };
  bars("integrated_error", "Integrated average error ē, eq. (18)", "ē [coverage units]", "%.1f");
  bars("path_length", "Mean path length (PL)", "path length per agent [units]", "%.0f");
  s << "unset multiplot\n";
  return runGnuplot(dir, "fig5", s.str(), fn);
}

}  // namespace cov::report
