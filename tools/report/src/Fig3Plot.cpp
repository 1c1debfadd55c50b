// Fig. 3: the motion action per agent (plotFig3).
#include <cov/report/Plots.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>
#include <stdexcept>

#include "Gnuplot.h"
#include "PlotInputs.h"

namespace cov::report {

using namespace plot;  // the gnuplot module and the input checks

PlotResult plotFig3(const std::string& dir, const std::string& motionCsv, int agents,
                    const std::string& title, const std::string& name) {
  const char* fn = "plotFig3()";
  if (motionCsv.empty()) throw std::invalid_argument("plotFig3(): empty file name");
  if (agents < 1)
    throw std::invalid_argument("plotFig3(): agents=" + std::to_string(agents) + " is < 1");
  requireScriptable({motionCsv, title}, fn);
  const std::string png = joinPath(dir, name + ".png");
  CsvTable motion;
  std::string err =
      readCsv(dir, motionCsv, {"t", "agent", "total", "global", "local"}, true, motion);
  if (!err.empty()) return failure(png, std::string(fn) + ": " + err);

  // The ids and a common y range come from the file: panels on one scale compare at a glance.
  std::set<double> ids;
  double top = 0.0;
  const int ca = motion.column("agent");
  const int cols[] = {motion.column("total"), motion.column("global"), motion.column("local")};
  for (const auto& row : motion.rows) {
    try {
      if (static_cast<std::size_t>(ca) < row.size()) ids.insert(std::stod(row[ca]));
      for (int c : cols)
        if (static_cast<std::size_t>(c) < row.size()) {
          const double v = std::stod(row[c]);
          if (std::isfinite(v)) top = std::max(top, v);
        }
    } catch (const std::exception&) {
      // A non-numeric cell is skipped here as gnuplot will skip it.
    }
  }
  if (static_cast<int>(ids.size()) < agents)
    return failure(png, std::string(fn) + ": '" + joinPath(dir, motionCsv) + "' holds " +
                            std::to_string(ids.size()) + " agent(s), expected " +
                            std::to_string(agents));
  if (!(top > 0.0)) top = 1.0;

  const int ncol = agents <= 2 ? agents : (agents <= 4 ? 2 : 3);
  const int nrow = (agents + ncol - 1) / ncol;
  const int width = 560 * ncol, height = 290 * nrow + 110;
  // Fractions of the canvas: fixed pixel margins for the title, legend and axis labels.
  const double topFrac = 1.0 - 95.0 / height, bottomFrac = 62.0 / height;

  const std::string mq = gpQuote(motionCsv, fn);
  auto s = scriptStream();
  s << preamble(name, width, height, fn) << "set multiplot layout " << nrow << "," << ncol
    << " title " << gpQuote(title, fn) << " font \",14\" margins " << num(80.0 / width) << ",0.985,"
    << num(bottomFrac) << "," << num(topFrac) << " spacing " << num(45.0 / width) << ","
    << num(75.0 / height) << "\n"
    << "set yrange [0:" << num(1.08 * top) << "]\n"
    << "set key at screen 0.5, screen " << num(1.0 - 42.0 / height)
    << " center center horizontal samplen 4 spacing 1.1 width 2\n";

  // Rows may come grouped by agent or interleaved by time. A NaN on rows of other agents
  // would break the line at every step; instead those rows repeat the agent's last point
  // (x0, y0), which draws nothing, so both orders give one continuous line per agent.
  auto curve = [&](double id, const char* column) {
    auto c = scriptStream();
    c << "x0 = y0 = NaN, " << mq << " using (column(\"agent\") == " << num(id)
      << " ? (x0 = column(\"t\")) : x0):(column(\"agent\") == " << num(id) << " ? (y0 = column(\""
      << column << "\")) : y0)";
    return c.str();
  };
  int k = 0;
  for (auto it = ids.begin(); k < agents; ++it, ++k) {
    const double id = *it;
    s << "set title 'agent " << num(id) << "' font ',11'\n";
    if (k == 0) s << "set key\n";
    if (k == 1) s << "unset key\n";
    s << (k / ncol == nrow - 1 || k + ncol >= agents ? "set xlabel 'time [units]'\n"
                                                     : "unset xlabel\n")
      << (k % ncol == 0 ? "set ylabel 'motion action [units/time]'\n" : "unset ylabel\n") << "plot "
      << curve(id, "total") << " with lines lw 1.5 lc rgb '" << kColours[0]
      << "' title 'total |u|', \\\n"
      << "  " << curve(id, "global") << " with lines lw 2 dt 3 lc rgb '" << kColours[2]
      << "' title 'global part', \\\n"
      << "  " << curve(id, "local") << " with lines lw 1.5 dt 2 lc rgb '" << kColours[3]
      << "' title 'local part'\n";
  }
  s << "unset multiplot\n";
  return runGnuplot(dir, name, s.str(), fn);
}

}  // namespace cov::report
