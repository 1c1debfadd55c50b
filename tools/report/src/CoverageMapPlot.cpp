// Fig. 1: one coverage snapshot (plotCoverageMap).
#include <cov/report/Plots.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <stdexcept>

#include "Gnuplot.h"
#include "PlotInputs.h"

namespace cov::report {

using namespace plot;  // the gnuplot module and the input checks

PlotResult plotCoverageMap(const std::string& dir, const std::string& snapshotStem, double target,
                           const std::string& title) {
  const char* fn = "plotCoverageMap()";
  if (snapshotStem.empty()) throw std::invalid_argument("plotCoverageMap(): empty snapshotStem");
  if (!(target > 0.0))
    throw std::invalid_argument("plotCoverageMap(): target=" + num(target) + " is not > 0");
  requireScriptable({snapshotStem, title}, fn);
  const std::string png = joinPath(dir, snapshotStem + ".png");
  const std::string mapFile = snapshotStem + "-map.dat";
  const std::string agentsFile = snapshotStem + "-agents.csv";
  const std::string objectivesFile = snapshotStem + "-objectives.csv";
  const std::string domainFile = snapshotStem + "-domain.csv";

  CsvTable agents, objectives, domain;
  std::string err = checkMapFile(dir, mapFile);
  if (err.empty()) err = readCsv(dir, agentsFile, {"agent", "x", "y", "radius"}, false, agents);
  if (err.empty()) err = readCsv(dir, objectivesFile, {"x", "y", "assigned"}, false, objectives);
  if (err.empty()) err = readCsv(dir, domainFile, {"x", "y"}, true, domain);
  // Obstacles (docs/MODEL.md §10): a file only for a domain that has them.
  CsvTable obstacles;
  const std::string obstaclesFile = snapshotStem + "-obstacles.csv";
  if (err.empty() && std::ifstream(joinPath(dir, obstaclesFile)).good())
    err = readCsv(dir, obstaclesFile, {"x", "y", "half"}, true, obstacles);
  if (!err.empty()) return failure(png, std::string(fn) + ": " + err);

  auto s = scriptStream();
  s << preamble(snapshotStem, 840, 700, fn);
  // One plot command cannot read comma- and whitespace-separated files together, so the
  // CSVs are first copied into (whitespace) datablocks; an empty table would leave no
  // datablock behind, so it is skipped and only its legend entry is drawn.
  const bool haveAgents = !agents.rows.empty(), haveObjectives = !objectives.rows.empty();
  // Optional columns ux,uy (the motion action u_i): Fig. 1 draws it as a straight line from
  // the agent. Scaled so that the largest |u| of the snapshot spans one footprint radius.
  const int cux = agents.column("ux"), cuy = agents.column("uy"), cr = agents.column("radius");
  double maxU = 0.0, maxR = 0.0;
  for (const auto& row : agents.rows) {
    try {
      if (cux >= 0 && cuy >= 0 && static_cast<std::size_t>(std::max(cux, cuy)) < row.size())
        maxU = std::max(maxU, std::hypot(std::stod(row[cux]), std::stod(row[cuy])));
      if (static_cast<std::size_t>(cr) < row.size()) maxR = std::max(maxR, std::stod(row[cr]));
    } catch (const std::exception&) {
      // Left to gnuplot, which skips what is not a number.
    }
  }
  const bool haveAction = haveAgents && std::isfinite(maxU) && maxU > 0.0 && maxR > 0.0;
  // Optional columns body_x, body_y, theta (unicycles, docs/MODEL.md §8): the body and an
  // arrow along its heading, half a footprint radius long.
  const bool haveHeading = haveAgents && agents.column("theta") >= 0 && maxR > 0.0;
  const int bodyColumn = haveAction ? 7 : 5;  // in the datablock, after x y radius agent [ux uy]
  if (haveAgents)
    s << "set table $agents\nplot " << gpQuote(agentsFile, fn)
      << " using \"x\":\"y\":\"radius\":\"agent\"" << (haveAction ? ":\"ux\":\"uy\"" : "")
      << (haveHeading ? ":\"body_x\":\"body_y\":\"theta\"" : "") << " with table\n";
  if (haveObjectives)
    s << "set table $objectives\nplot " << gpQuote(objectivesFile, fn)
      << " using \"x\":\"y\":\"assigned\" with table\n";
  if (!obstacles.rows.empty())
    s << "set table $obstacles\nplot " << gpQuote(obstaclesFile, fn)
      << " using \"x\":\"y\":\"half\" with table\n";
  s << "set table $domain\nplot " << gpQuote(domainFile, fn) << " using \"x\":\"y\" with table\n"
    << "unset table\n"
    << "set datafile separator whitespace\n"
    << "set datafile nocolumnheaders\n";

  const std::string t = num(target);
  s << "set title " << gpQuote(title, fn) << " font \",13\"\n"
    << "set xlabel 'x [units]'\nset ylabel 'y [units]'\n"
    << "set cblabel 'coverage level Λ [coverage units]' offset 2,0\n"
    << "unset grid\nset border 15\nset xtics mirror\nset ytics mirror\n"
    << "set size ratio -1\n"
    << "set autoscale fix\n"
    << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
    // Fixed range so that snapshots of one run compare; Λ above 2Λ* saturates.
    << "set cbrange [0:" << num(2.0 * target)
    << "]\n"
    // Diverging: under-covered blue, Λ* light grey (not white, the page), over-covered red.
    << "set palette defined (0 '#3b4cc0', 0.5 '#dcdcdc', 1 '#b40426')\n"
    << "set cbtics ('0' 0, '" << num(0.5 * target) << "' " << num(0.5 * target) << ", 'Λ* = " << t
    << "' " << t << ", '" << num(1.5 * target) << "' " << num(1.5 * target) << ", '"
    << num(2.0 * target) << "' " << num(2.0 * target) << ")\n"
    << "set rmargin 16\nset bmargin 5.5\nset tmargin 2.5\n"
    << "set key at screen 0.5, screen 0.012 center bottom horizontal maxrows 2 Left reverse "
       "box width 1 samplen 2.5\n";

  s << "plot " << gpQuote(mapFile, fn) << " using 1:2:3 with image notitle, \\\n"
    << "  $domain using 1:2 with lines lw 2 lc rgb 'black' title 'domain boundary', \\\n";
  if (!obstacles.rows.empty())
    s << "  $obstacles using 1:2:3:3 with boxxyerror fs solid 1.0 noborder lc rgb '#404040' "
         "title 'obstacle', \\\n";
  if (haveAction)
    s << "  $agents using 1:2:($5 * " << num(maxR / maxU) << "):($6 * " << num(maxR / maxU)
      << ") with vectors nohead lw 2 lc rgb '#00a000' title 'motion action u (largest = R)', \\\n";
  if (haveHeading) {
    const std::string bx = std::to_string(bodyColumn), by = std::to_string(bodyColumn + 1),
                      th = "$" + std::to_string(bodyColumn + 2), len = num(0.5 * maxR);
    s << "  $agents using " << bx << ":" << by << ":(" << len << "*cos(" << th << ")):(" << len
      << "*sin(" << th << ")) with vectors head filled size screen 0.01,25 lw 2 "
      << "lc rgb '#e07000' title 'body and heading θ (unicycle)', \\\n";
  }
  if (haveAgents)
    s << "  $agents using 1:2:3 with circles lw 1.5 dt 2 lc rgb 'black' fs empty notitle, \\\n"
      << "  $agents using 1:2 with points pt 7 ps 1.1 lc rgb 'black' title 'agent', \\\n"
      << "  $agents using 1:2:(sprintf('%g', $4)) with labels offset char 0.9, char 0.7 "
         "font ',8' notitle, \\\n";
  else
    s << "  keyentry with points pt 7 ps 1.1 lc rgb 'black' title 'agent', \\\n";
  s << "  keyentry with lines lw 1.5 dt 2 lc rgb 'black' title 'footprint (radius R)', \\\n";
  if (haveObjectives)
    s << "  $objectives using 1:($3 == 0 ? $2 : NaN) with points pt 12 ps 1.8 lw 2 "
         "lc rgb 'black' title 'objective, unassigned', \\\n"
      << "  $objectives using 1:($3 != 0 ? $2 : NaN) with points pt 13 ps 1.8 "
         "lc rgb 'black' title 'objective, assigned'\n";
  else
    s << "  keyentry with points pt 12 ps 1.8 lw 2 lc rgb 'black' "
         "title 'objective, unassigned', \\\n"
      << "  keyentry with points pt 13 ps 1.8 lc rgb 'black' title 'objective, assigned'\n";
  return runGnuplot(dir, snapshotStem, s.str(), fn);
}

}  // namespace cov::report
