#include "Gnuplot.h"

#include <cov/process/Spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <locale>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace cov::report::plot {

namespace {

const char* const kInstallHint = "gnuplot not found: apt-get install gnuplot-nox";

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

}  // namespace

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

void requireScriptable(const std::vector<std::string>& texts, const char* function) {
  for (const auto& t : texts) (void)gpQuote(t, function);
}

std::string joinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

// noenhanced: titles and labels come from callers and file names, where '_' or '^' must stay
// literal; Λ, ê, ē are written as UTF-8 instead.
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

PlotResult failure(const std::string& png, const std::string& message) {
  return PlotResult{png, false, message};
}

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

}  // namespace cov::report::plot

namespace cov::report {

void warnIfNotMade(const PlotResult& r, std::ostream& os) {
  if (!r.ok) os << "warning: picture " << r.png << " not made: " << r.message << "\n";
}

}  // namespace cov::report
