// Fig. 2: mean power, ê and ē, box plots of Λ (plotFig2).
#include <cov/report/Plots.h>

#include <stdexcept>

#include "Gnuplot.h"
#include "PlotInputs.h"

namespace cov::report {

using namespace plot;  // the gnuplot module and the input checks

PlotResult plotFig2(const std::string& dir, const std::string& timeseriesCsv,
                    const std::string& boxCsv, double target, const std::string& title,
                    const std::string& name) {
  const char* fn = "plotFig2()";
  if (timeseriesCsv.empty() || boxCsv.empty())
    throw std::invalid_argument("plotFig2(): empty file name");
  requireScriptable({timeseriesCsv, boxCsv, title}, fn);
  const std::string png = joinPath(dir, name + ".png");
  CsvTable ts, box;
  std::string err =
      readCsv(dir, timeseriesCsv, {"t", "rms_error", "mean_error", "mean_power"}, true, ts);
  if (err.empty())
    err = readCsv(dir, boxCsv, {"t", "min", "q1", "median", "q3", "max", "mean"}, true, box);
  if (!err.empty()) return failure(png, std::string(fn) + ": " + err);

  const std::string tsq = gpQuote(timeseriesCsv, fn), bq = gpQuote(boxCsv, fn);
  auto s = scriptStream();
  s << preamble(name, 1800, 560, fn) << "set multiplot layout 1,3 title " << gpQuote(title, fn)
    << " font \",14\" margins 0.045,0.985,0.12,0.86 spacing 0.065,0\n"
    << "set xlabel 'time [units]'\n"
    << "set key top right opaque box\n";

  // Left: the team-mean power; the dashed line is its time mean, the figure the paper
  // quotes (499 for Λ* = 50). Sample 0 holds no step, so it is left out, as in Summary.
  s << "set title 'Mean coverage power' font ',12'\n"
    << "set ylabel 'mean power K [units]'\n"
    << "set yrange [0:*]\n"
    << "stats " << tsq << " using \"mean_power\" every ::1 nooutput name 'P'\n"
    << "plot " << tsq << " using \"t\":\"mean_power\" with lines lw 1.2 lc rgb '" << kColours[0]
    << "' title 'team mean of K_i', \\\n"
    << "  P_mean with lines dt 2 lw 1.5 lc rgb 'black' title sprintf('time mean = %.0f', "
       "P_mean)\n";

  // Middle: ê, eq. (17), with its running time mean ē, eq. (18).
  s << "set title 'Average absolute error' font ',12'\n"
    << "set ylabel 'error [coverage units]'\n"
    << "set yrange [0:*]\n"
    << "plot " << tsq << " using \"t\":\"rms_error\" with lines lw 1.5 lc rgb '" << kColours[0]
    << "' title 'ê, eq. (17)', \\\n"
    << "  " << tsq << " using \"t\":\"mean_error\" with lines lw 1.5 dt 2 lc rgb '" << kColours[3]
    << "' title 'ē, eq. (18)'\n";

  // Right: one box per sampled time, evenly spaced (categorical), as a box-plot chart is
  // read; the tick labels carry the times.
  s << "set title 'Distribution of Λ over the domain' font ',12'\n"
    << "set ylabel 'Λ [coverage units]'\n"
    << "set yrange [0:*]\n"
    // Head room for the legend above the whiskers; the x range is the boxes' own.
    << "set autoscale xfix\n"
    << "set offsets 0.6, 0.6, graph 0.22, 0\n"
    << "set boxwidth 0.5\n"
    // An arrow spans the whole width, where a plotted constant would stop at the outer boxes.
    << "set arrow from graph 0, first " << num(target) << " to graph 1, first " << num(target)
    << " nohead dt 2 lw 1.5 lc rgb '#404040' back\n"
    << "set style fill solid 0.35 border -1\n"
    << "set grid noxtics ytics\n"
    << "plot " << bq << " using 0:\"q1\":\"min\":\"max\":\"q3\":xtic(sprintf('%g', column(\"t\")))"
    << " with candlesticks whiskerbars 0.5 lw 1.2 lc rgb '" << kColours[0]
    << "' title 'min, Q1, Q3, max', \\\n"
    << "  " << bq << " using 0:\"median\":\"median\":\"median\":\"median\" with candlesticks "
    << "lw 2.5 lc rgb 'black' title 'median', \\\n"
    << "  " << bq << " using 0:\"mean\" with points pt 2 ps 1.3 lw 1.5 lc rgb '" << kColours[3]
    << "' title 'mean', \\\n"
    << "  keyentry with lines dt 2 lw 1.5 lc rgb '#404040' title 'Λ* = " << num(target) << "'\n"
    << "unset multiplot\n";
  return runGnuplot(dir, name, s.str(), fn);
}

}  // namespace cov::report
