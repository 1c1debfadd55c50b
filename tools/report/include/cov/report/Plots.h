#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace cov::report {

/// What one picture writer did. A failure of gnuplot (not installed, a script error, a
/// missing or malformed input file) is an expected outcome, reported here, never thrown.
struct PlotResult {
  std::string png;  //!< `<dir>/<name>.png`, the picture written (or that would have been)
  bool ok{false};
  std::string message;  //!< on failure: why, with gnuplot's stderr; on success: "wrote ..."
};

/// "warning: picture <png> not made: <message>" on `os` when `r` failed; nothing otherwise.
void warnIfNotMade(const PlotResult& r, std::ostream& os);

// Every writer below reads files that cov-run wrote into `dir` (names relative to `dir`),
// writes `<name>.gp` there, runs `gnuplot <name>.gp` with `dir` as the working directory,
// stderr to `<name>.gp.log`, and checks that `<name>.png` is a non-empty PNG. The .gp is
// left behind so a figure can be restyled by hand and re-run. @throw std::invalid_argument
// only for misuse (an empty list, lists of different lengths, agents < 1, a newline in a
// name or title).

/// Fig. 1: one coverage snapshot as a colour map of Λ over [0, 2Λ*] (fixed, so snapshots
/// compare), agents, their footprints, the objectives and the domain outline, to
/// `<snapshotStem>.png`. Reads `<snapshotStem>-map.dat` ("x y lambda" cell centres, a blank
/// line between grid rows, NaN outside D_x), `-agents.csv` (agent,x,y,radius,power and,
/// optionally, ux,uy: the motion action, drawn as a green line as in Fig. 1, the largest
/// scaled to one radius), `-objectives.csv` (id,x,y,cells,assigned) and `-domain.csv` (x,y
/// closed polyline). Header-only agent or objective files are fine (legend entry only).
PlotResult plotCoverageMap(const std::string& dir, const std::string& snapshotStem, double target,
                           const std::string& title);

/// Fig. 2 panel, to `<name>.png`: mean power vs time, ê (and ē) vs time, box plots of Λ at
/// the sampled times with Λ* = `target` dashed. `timeseriesCsv`: t,rms_error,mean_error,
/// mean_power,...; `boxCsv`: t,min,q1,median,q3,max,mean.
PlotResult plotFig2(const std::string& dir, const std::string& timeseriesCsv,
                    const std::string& boxCsv, double target, const std::string& title,
                    const std::string& name = "fig2");

/// Fig. 3, to `<name>.png`: one subplot per agent of the motion action over time, total |u|
/// continuous, global part dotted, local part dashed. `motionCsv`: t,agent,total,global,
/// local, rows in any order of agents (grouped or interleaved by time). The first `agents`
/// agent ids found (in increasing order) are drawn.
PlotResult plotFig3(const std::string& dir, const std::string& motionCsv, int agents,
                    const std::string& title, const std::string& name = "fig3");

/// Fig. 5 panel, to `fig5.png`: ê over time, one line per setting (`settingLabels[i]` names
/// `timeseriesCsvs[i]`); integrated error ē and mean path length per setting as bar charts
/// from `settingsCsv` (power,integrated_error,path_length,steady_error,mean_power_steady).
PlotResult plotFig5(const std::string& dir, const std::vector<std::string>& settingLabels,
                    const std::vector<std::string>& timeseriesCsvs, const std::string& settingsCsv,
                    const std::string& title);

}  // namespace cov::report
