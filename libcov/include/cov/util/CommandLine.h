// What every program of the project does at its command line: the same checks of option
// values, and the same policy at `main` (docs/ARCHITECTURE.md, "Errors"): `PROGRAM: error: ...` on
// stderr, exit 2 for a usage error, 1 for any other error.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cov {

/// A command line that cannot be used.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown by a parser on -h/--help: runMain prints the usage and exits 0.
struct HelpRequested {};

/// The value of the option at argv[i], the next argument, moving i onto it.
/// @throw UsageError "OPT needs a value" when there is none.
inline std::string optionValue(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw UsageError(std::string(argv[i]) + " needs a value");
  return argv[++i];
}

/// A finite number ≥ lo. @throw UsageError naming the option and the value.
inline double parseNumber(const std::string& opt, const std::string& v,
                          double lo = -std::numeric_limits<double>::infinity()) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x) || x < lo) {
    std::ostringstream os;
    os << opt << " \"" << v << "\": expected a number";
    if (std::isfinite(lo)) os << " >= " << lo;
    throw UsageError(os.str());
  }
  return x;
}

/// A whole number ≥ lo. @throw UsageError naming the option and the value.
inline long parseInteger(const std::string& opt, const std::string& v, long lo) {
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || x < lo)
    throw UsageError(opt + " \"" + v + "\": expected an integer >= " + std::to_string(lo));
  return x;
}

/// Runs a program's body under the project's error policy. @return its exit code.
template <class Body>
int runMain(const char* program, const std::string& usage, Body&& body) {
  try {
    return body();
  } catch (const HelpRequested&) {
    std::cout << usage;
    return 0;
  } catch (const UsageError& e) {
    std::cerr << program << ": error: " << e.what() << "\n(" << program << " --help for usage)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace cov
