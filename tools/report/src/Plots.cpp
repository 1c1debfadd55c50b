#include <cov/process/Spawn.h>
#include <cov/report/Plots.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <locale>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace cov::report {

namespace {

const char* const kInstallHint = "gnuplot not found: apt-get install gnuplot-nox";

// Colours (Tableau 10): distinct in print and for the common colour-vision deficiencies.
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr std::size_t kColourCount = sizeof(kColours) / sizeof(kColours[0]);

// A script is written with the classic locale: a German LC_NUMERIC must not turn 0.5 into
// "0,5", which gnuplot would read as two fields.
std::ostringstream scriptStream() {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(12);
  return s;
}

std::string num(double v) {
  auto s = scriptStream();
  s << v;
  return s.str();
}

// A gnuplot single-quoted string is taken literally except that '' stands for one quote,
// so any file name or title survives; a newline cannot be written at all.
std::string gpQuote(const std::string& text, const char* function) {
  if (text.find_first_of("\n\r") != std::string::npos)
    throw std::invalid_argument(std::string(function) + ": a newline in \"" + text +
                                "\" cannot be written into a gnuplot script");
  std::string q = "'";
  for (char c : text) {
    q += c;
    if (c == '\'') q += '\'';
  }
  return q + "'";
}

// Misuse is reported before any file is read: a title that cannot be written is the
// caller's bug whatever the inputs are.
void requireScriptable(const std::vector<std::string>& texts, const char* function) {
  for (const auto& t : texts) (void)gpQuote(t, function);
}

std::string joinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\"");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  return out;
}

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

// Reads `file` and checks that its header holds `required`. gnuplot only warns about a
// column name it cannot find and then draws an empty curve, so the check is done here,
// where it can name the file and the column. Returns an empty string when all is well.
std::string readCsv(const std::string& dir, const std::string& file,
                    const std::vector<std::string>& required, bool needRows, CsvTable& table) {
  const std::string path = joinPath(dir, file);
  std::ifstream in(path);
  if (!in) return "missing input file '" + path + "'";
  std::string line;
  while (std::getline(in, line) && trim(line).empty()) {
  }
  if (trim(line).empty()) return "input file '" + path + "' is empty";
  table.header = splitCsv(line);
  for (const auto& name : required)
    if (table.column(name) < 0)
      return "input file '" + path + "': header \"" + trim(line) + "\" lacks column \"" + name +
             "\"";
  while (std::getline(in, line))
    if (!trim(line).empty()) table.rows.push_back(splitCsv(line));
  if (needRows && table.rows.empty()) return "input file '" + path + "' has no data rows";
  return "";
}

// The map is whitespace-separated "x y lambda"; it is read by gnuplot, here it is only
// checked that it exists and that its first record has three fields.
std::string checkMapFile(const std::string& dir, const std::string& file) {
  const std::string path = joinPath(dir, file);
  std::ifstream in(path);
  if (!in) return "missing input file '" + path + "'";
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::istringstream ss(t);
    std::string a, b, c;
    if (!(ss >> a >> b >> c))
      return "input file '" + path + "': expected records \"x y lambda\", got \"" + t + "\"";
    return "";
  }
  return "input file '" + path + "' has no data rows";
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The tail is what matters in a long log: gnuplot stops at the first error.
std::string lastChars(const std::string& s, std::size_t n) {
  std::string t = s;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t.size() <= n ? t : "..." + t.substr(t.size() - n);
}

bool isPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  if (!in.read(sig, sizeof(sig))) return false;
  return std::memcmp(sig, "\x89PNG\r\n\x1a\n", sizeof(sig)) == 0;
}

PlotResult failure(const std::string& png, const std::string& message) {
  return PlotResult{png, false, message};
}

// Writes <dir>/<name>.gp and runs gnuplot on it inside `dir`, so the script names its
// inputs relative to the folder and can be re-run by hand from there.
PlotResult runGnuplot(const std::string& dir, const std::string& name, const std::string& script,
                      const char* function) {
  const std::string gp = name + ".gp";
  const std::string png = joinPath(dir, name + ".png");
  const std::string prefix = std::string(function) + ": ";
  {
    std::ofstream out(joinPath(dir, gp));
    out << script;
    if (!out) return failure(png, prefix + "cannot write '" + joinPath(dir, gp) + "'");
  }
  const std::string gnuplot = process::findProgram("gnuplot");
  if (gnuplot.empty()) return failure(png, prefix + kInstallHint);
  // A stale picture from an earlier run must not pass for this one.
  std::remove(png.c_str());

  const std::string log = gp + ".log";
  const std::string workDir = dir.empty() ? "." : dir;
  process::SpawnOptions o;
  o.workDir = workDir;
  o.stdinFile = "/dev/null";  // a stray `pause` or prompt must not wait for a terminal
  o.outputFile = log;
  process::Spawned child;
  try {
    child = process::spawn(gnuplot, {gp}, o);
  } catch (const std::system_error& e) {
    return failure(png, prefix + "fork() failed: " + e.code().message());
  }
  const std::optional<int> waited = process::waitFor(child.pid);
  if (!waited) return failure(png, prefix + "waitpid() failed: " + std::strerror(errno));
  const int status = *waited;
  const std::string logPath = joinPath(dir, log);
  if (child.failed == process::SpawnStep::kExec) return failure(png, prefix + kInstallHint);
  if (!child.started())
    return failure(png, prefix + "cannot enter '" + workDir + "' or write '" + logPath + "'");
  const std::string logText = readText(logPath);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    // gnuplot opens the output before it plots: what an error leaves is a blank or half page.
    std::remove(png.c_str());
    return failure(png, prefix + "gnuplot failed on '" + joinPath(dir, gp) + "' (" + how +
                            "): " + lastChars(logText, 2000));
  }
  struct stat st {};
  if (::stat(png.c_str(), &st) != 0 || st.st_size == 0 || !isPng(png))
    return failure(png, prefix + "gnuplot ran but wrote no PNG '" + png + "'" +
                            (logText.empty() ? "" : ": " + lastChars(logText, 2000)));
  std::string message = "wrote " + png;
  // Warnings (e.g. a curve with no valid points) leave a picture, but one worth a look.
  if (logText.find("warning") != std::string::npos)
    message += " (gnuplot warnings in " + logPath + ": " + lastChars(logText, 500) + ")";
  return PlotResult{png, true, message};
}

// The lines every script starts with. noenhanced: titles and labels come from callers and
// file names, where '_' or '^' must stay literal; Λ, ê, ē are written as UTF-8 instead.
std::string preamble(const std::string& name, int width, int height, const char* function) {
  auto s = scriptStream();
  s << "# Written by cov::report::" << function << "; re-run with: gnuplot " << name << ".gp\n"
    << "set encoding utf8\n"
    << "set terminal pngcairo size " << width << "," << height << " font \"sans,10\" noenhanced\n"
    << "set output " << gpQuote(name + ".png", function) << "\n"
    << "set datafile separator \",\"\n"
    << "set datafile columnheaders\n"
    // Per axis: a bare `set tics` would also switch on the x2/y2 tics.
    << "set xtics out nomirror\nset ytics out nomirror\n"
    << "set border 3\n"
    << "set grid lc rgb '#d0d0d0' lw 0.6 dt 3\n";
  return s.str();
}

}  // namespace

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
  if (haveAgents)
    s << "set table $agents\nplot " << gpQuote(agentsFile, fn)
      << " using \"x\":\"y\":\"radius\":\"agent\"" << (haveAction ? ":\"ux\":\"uy\"" : "")
      << " with table\n";
  if (haveObjectives)
    s << "set table $objectives\nplot " << gpQuote(objectivesFile, fn)
      << " using \"x\":\"y\":\"assigned\" with table\n";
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
  if (haveAction)
    s << "  $agents using 1:2:($5 * " << num(maxR / maxU) << "):($6 * " << num(maxR / maxU)
      << ") with vectors nohead lw 2 lc rgb '#00a000' title 'motion action u (largest = R)', \\\n";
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
