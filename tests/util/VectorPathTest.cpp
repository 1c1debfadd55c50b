#include <cov/util/VectorPath.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace cov {
namespace {

bool cpuHasAvx2AndFma() {
#if defined(__GNUC__) && defined(__x86_64__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

VectorPath cpuPath() { return cpuHasAvx2AndFma() ? VectorPath::avx2 : VectorPath::baseline; }

// The path is chosen once per process, at the first call: each case runs in a new process
// (gtest's "threadsafe" death tests run this test again in a fresh copy of the program),
// which exits with 10 + the path it took.
int exitCodeOf(VectorPath path) { return 10 + static_cast<int>(path); }

void setPathVariable(const char* value) {
  if (value != nullptr)
    setenv("COV_VECTOR_PATH", value, 1);
  else
    unsetenv("COV_VECTOR_PATH");
}

void expectFreshProcessTakes(const char* variable, VectorPath expected) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setPathVariable(variable);
        std::exit(exitCodeOf(vectorPath()));
      },
      testing::ExitedWithCode(exitCodeOf(expected)), "")
      << "COV_VECTOR_PATH=" << (variable != nullptr ? variable : "(unset)");
}

TEST(VectorPath, NamesBothPaths) {
  EXPECT_STREQ(vectorPathName(VectorPath::baseline), "baseline");
  EXPECT_STREQ(vectorPathName(VectorPath::avx2), "avx2");
}

TEST(VectorPath, TakesAvx2ExactlyWhenTheCpuHasAvx2AndFma) {
  expectFreshProcessTakes(nullptr, cpuPath());
}

TEST(VectorPath, EnvironmentBaselinePinsTheTwoLaneCode) {
  expectFreshProcessTakes("baseline", VectorPath::baseline);
}

TEST(VectorPath, OnlyBaselineIsAChoiceOtherValuesLeaveItToTheCpu) {
  expectFreshProcessTakes("avx2", cpuPath());
  expectFreshProcessTakes("", cpuPath());
}

TEST(VectorPath, TheEnvironmentIsReadOnceAtTheFirstCall) {
  if (!cpuHasAvx2AndFma()) GTEST_SKIP() << "one path only on this CPU";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setPathVariable(nullptr);
        const VectorPath first = vectorPath();
        setPathVariable("baseline");  // too late: the choice is made
        std::exit(vectorPath() == first ? exitCodeOf(first) : 1);
      },
      testing::ExitedWithCode(exitCodeOf(VectorPath::avx2)), "");
}

TEST(VectorPath, SetVectorPathSwitchesAndRefusesAvx2ThatTheCpuLacks) {
  const VectorPath before = vectorPath();
  setVectorPath(VectorPath::baseline);
  EXPECT_EQ(vectorPath(), VectorPath::baseline);
  if (cpuHasAvx2AndFma()) {
    setVectorPath(VectorPath::avx2);
    EXPECT_EQ(vectorPath(), VectorPath::avx2);
  } else {
    EXPECT_THROW(setVectorPath(VectorPath::avx2), std::invalid_argument);
    EXPECT_EQ(vectorPath(), VectorPath::baseline);
  }
  setVectorPath(before);
}

}  // namespace
}  // namespace cov
