#include <cov/util/CommandLine.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace cov {
namespace {

// An argv as main receives it, from strings: argv[argc] is a null pointer.
struct Argv {
  explicit Argv(std::vector<std::string> words) : strings(std::move(words)) {
    for (std::string& s : strings) pointers.push_back(s.data());
    pointers.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(pointers.size()) - 1; }
  char** argv() { return pointers.data(); }

  std::vector<std::string> strings;
  std::vector<char*> pointers;
};

// The message of the UsageError that f throws (fails the test when it throws none).
template <class F>
std::string usageErrorOf(F&& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UsageError";
  return "";
}

TEST(OptionValue, TakesTheNextArgumentAndMovesOntoIt) {
  Argv a({"cov-run", "--seed", "7", "--quiet"});
  int i = 1;
  EXPECT_EQ(optionValue(a.argc(), a.argv(), i), "7");
  EXPECT_EQ(i, 2);  // the option loop's ++i then reaches --quiet
}

TEST(OptionValue, TakesAnythingThatFollowsEvenAnOption) {
  Argv a({"cov-run", "--out", "--quiet"});
  int i = 1;
  EXPECT_EQ(optionValue(a.argc(), a.argv(), i), "--quiet");
  EXPECT_EQ(i, 2);
}

TEST(OptionValue, RefusesTheLastArgumentNamingTheOption) {
  Argv a({"cov-run", "scenario.ini", "--seed"});
  int i = 2;
  EXPECT_EQ(usageErrorOf([&] { optionValue(a.argc(), a.argv(), i); }), "--seed needs a value");
  EXPECT_EQ(i, 2);
}

TEST(ParseNumber, AcceptsFiniteNumbersAtOrAboveTheBound) {
  EXPECT_DOUBLE_EQ(parseNumber("--rtf", "2.5"), 2.5);
  EXPECT_DOUBLE_EQ(parseNumber("--rtf", "-1e3"), -1000.0);  // no bound by default
  EXPECT_DOUBLE_EQ(parseNumber("--rtf", "0", 0.0), 0.0);    // the bound itself is allowed
}

TEST(ParseNumber, RefusesWhatIsNotAFiniteNumberAtOrAboveTheBound) {
  const auto error = [](const std::string& v, double lo) {
    return usageErrorOf([&] { parseNumber("--rtf", v, lo); });
  };
  const double none = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(error("", none), "--rtf \"\": expected a number");
  EXPECT_EQ(error("3x", none), "--rtf \"3x\": expected a number");
  EXPECT_EQ(error("nan", none), "--rtf \"nan\": expected a number");
  EXPECT_EQ(error("1e400", none), "--rtf \"1e400\": expected a number");  // overflows to inf
  EXPECT_EQ(error("-0.5", 0.0), "--rtf \"-0.5\": expected a number >= 0");
}

TEST(ParseInteger, AcceptsWholeNumbersAtOrAboveTheBound) {
  EXPECT_EQ(parseInteger("--seeds", "12", 1), 12);
  EXPECT_EQ(parseInteger("--seeds", "1", 1), 1);
  EXPECT_EQ(parseInteger("--id", "-3", -5), -3);
}

TEST(ParseInteger, RefusesFractionsOverflowAndValuesBelowTheBound) {
  const auto error = [](const std::string& v) {
    return usageErrorOf([&] { parseInteger("--seeds", v, 1); });
  };
  EXPECT_EQ(error("1.5"), "--seeds \"1.5\": expected an integer >= 1");
  EXPECT_EQ(error(""), "--seeds \"\": expected an integer >= 1");
  EXPECT_EQ(error("0"), "--seeds \"0\": expected an integer >= 1");
  EXPECT_EQ(error("99999999999999999999"),  // past LONG_MAX: strtol's ERANGE
            "--seeds \"99999999999999999999\": expected an integer >= 1");
}

// What runMain prints and returns for a body.
struct MainOutcome {
  int code;
  std::string out, err;
};

template <class Body>
MainOutcome runUnderPolicy(Body&& body) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = runMain("cov-x", "usage: cov-x FILE\n", body);
  std::string err = testing::internal::GetCapturedStderr();
  std::string out = testing::internal::GetCapturedStdout();
  return {code, out, err};
}

TEST(RunMain, ReturnsTheBodysCodeAndPrintsNothing) {
  const MainOutcome r = runUnderPolicy([] { return 3; });
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

TEST(RunMain, HelpPrintsTheUsageOnStdoutAndExitsZero) {
  const MainOutcome r = runUnderPolicy([]() -> int { throw HelpRequested{}; });
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "usage: cov-x FILE\n");
  EXPECT_EQ(r.err, "");
}

TEST(RunMain, AUsageErrorIsOneLineOnStderrAndExitTwo) {
  const MainOutcome r = runUnderPolicy([]() -> int { throw UsageError("--seed needs a value"); });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "cov-x: error: --seed needs a value\n(cov-x --help for usage)\n");
}

TEST(RunMain, AnyOtherErrorIsOneLineOnStderrAndExitOne) {
  const MainOutcome r = runUnderPolicy([]() -> int {
    throw std::runtime_error("paper-sim1.ini: [mission] dt = \"-0.1\": must be > 0");
  });
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "cov-x: error: paper-sim1.ini: [mission] dt = \"-0.1\": must be > 0\n");
}

}  // namespace
}  // namespace cov
