#pragma once

// The gnuplot module of the figure writers: script text (locale, quoting, the common
// preamble) and the runner that writes a script beside its inputs and runs gnuplot on it.
// Internal to cov::report.

#include <cov/report/Plots.h>

#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace cov::report::plot {

// Colours (Tableau 10): distinct in print and for the common colour-vision deficiencies.
inline constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
inline constexpr std::size_t kColourCount = std::size(kColours);

/// A stream for script text, in the classic locale: a German LC_NUMERIC must not turn 0.5
/// into "0,5", which gnuplot would read as two fields.
std::ostringstream scriptStream();
/// `v` as script text (12 significant digits).
std::string num(double v);
/// `text` as a gnuplot single-quoted string, taken literally but for '' (one quote), so any
/// file name or title survives. @throw std::invalid_argument for a newline, which cannot be
/// written at all (`function` names the caller in the message)
std::string gpQuote(const std::string& text, const char* function);
/// Misuse is reported before any file is read: a title that cannot be written is the
/// caller's bug whatever the inputs are. @throw std::invalid_argument as gpQuote
void requireScriptable(const std::vector<std::string>& texts, const char* function);
std::string joinPath(const std::string& dir, const std::string& name);

/// The lines every script starts with: the pngcairo terminal of `width` × `height` pixels
/// writing `<name>.png`, CSV input with column headers, the axes and grid of every figure.
std::string preamble(const std::string& name, int width, int height, const char* function);

PlotResult failure(const std::string& png, const std::string& message);

/// Writes <dir>/<name>.gp and runs gnuplot on it inside `dir` (stderr to <name>.gp.log), so
/// the script names its inputs relative to the folder and can be re-run by hand from there;
/// checks that <name>.png is a non-empty PNG.
PlotResult runGnuplot(const std::string& dir, const std::string& name, const std::string& script,
                      const char* function);

}  // namespace cov::report::plot
