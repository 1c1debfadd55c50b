#include <cov/report/TextFile.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cov::report {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string tmpPath(const std::string& name) {
  fs::create_directories(fs::path(COV_TEST_TMP_DIR) / "textfile");
  return (fs::path(COV_TEST_TMP_DIR) / "textfile" / name).string();
}

// The bytes printf's "%.6g" and "%.10g" give, written out by hand: rounding to the precision,
// the switch to an exponent at 10^precision and below 10^-4, no trailing zeros, the signs of
// zero and NaN, the infinities and the integers (the trajectory's agent and objective).
TEST(TextFile, WritesTheBytesOfPrintfPercentG) {
  const std::string path = tmpPath("g.csv");
  {
    TextFile f(path);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double v : {0.0, -0.0, 0.1, 1.0 / 3.0, 123456.5, 1234567.0, 999999.5, 0.0001, 0.00001234,
                     -2.5e-300, nan, -nan, inf, -inf})
      f.number(v, 6).put(',');
    f.put('\n').number(1.0 / 3.0, 10).put(' ').number(12345678901.0, 10).put('\n');
    f.integer(0).put(',').integer(-1).put(',').integer(9223372036854775807LL).text("\nend\n");
    f.close();
  }
  EXPECT_EQ(readAll(path),
            "0,-0,0.1,0.333333,123456,1.23457e+06,1e+06,0.0001,1.234e-05,-2.5e-300,nan,-nan,inf,"
            "-inf,\n0.3333333333 1.23456789e+10\n0,-1,9223372036854775807\nend\n");
}

// formatGeneral's integer path against printf itself: values of every magnitude the path
// takes (10^-4 .. 10^p) and beyond, on and next to the powers of ten, halves that are exact
// ties, quarter steps, two-decimal values and raw bit patterns (NaN, subnormal, huge).
TEST(TextFile, FormatGeneralEqualsPrintfOnEveryKindOfValue) {
  std::mt19937_64 rng(11);
  std::vector<double> values = {0.5, 2.5, 123456.5, 999999.5, 999999.4, 0.1234565, 1e-4, 1e6};
  for (int k = -6; k <= 16; ++k) {
    const double t = std::pow(10.0, k);
    values.insert(values.end(), {t, std::nextafter(t, 0.0), std::nextafter(t, 1e300)});
  }
  for (int i = 0; i < 20000; ++i) {
    const double w =
        std::ldexp(static_cast<double>(rng() % 100000000) / 1e8, static_cast<int>(rng() % 70) - 35);
    std::uint64_t bits = rng();
    double raw;
    std::memcpy(&raw, &bits, sizeof raw);
    values.insert(values.end(), {w, std::round(w * 1e4) / 1e4, std::round(w * 100.0) / 100.0,
                                 static_cast<double>(rng() % 2000000) / 8.0, raw});
  }
  std::size_t checked = 0;
  for (int p : {1, 6, 10, 15})
    for (double v : values)
      for (double x : {v, -v}) {
        char want[64], got[64];
        std::snprintf(want, sizeof want, "%.*g", p, x);
        *formatGeneral(got, got + sizeof got, x, p) = '\0';
        ASSERT_STREQ(got, want) << "%." << p << "g of " << x;
        ++checked;
      }
  EXPECT_EQ(checked, 4u * 2u * (8u + 3u * 23u + 5u * 20000u));
}

// More than one buffer's worth (64 KiB) comes out whole and in order.
TEST(TextFile, ALongFileIsWrittenWholeAcrossFlushes) {
  const std::string path = tmpPath("long.csv");
  std::string expected;
  {
    TextFile f(path);
    for (int i = 0; i < 50000; ++i) {
      f.integer(i).put(',').number(i * 0.25, 6).text(" a longer piece of text\n");
      expected += std::to_string(i) + ',';
      char num[32];
      std::snprintf(num, sizeof num, "%.6g", i * 0.25);
      expected += std::string(num) + " a longer piece of text\n";
    }
    f.close();
  }
  EXPECT_GT(expected.size(), std::size_t{1} << 20);
  const std::string got = readAll(path);  // compared by size and first difference (no 1 MB diff)
  ASSERT_EQ(got.size(), expected.size());
  const auto diff = std::mismatch(got.begin(), got.end(), expected.begin());
  EXPECT_EQ(diff.first - got.begin(), got.end() - got.begin()) << "first difference";
}

TEST(TextFile, AFileThatCannotBeWrittenIsAnError) {
  try {
    TextFile f("/nonexistent-folder/x.csv");
    FAIL() << "opened a file in a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write '/nonexistent-folder/x.csv'");
  }
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TextFile full("/dev/full");  // opens, but every write fails with ENOSPC
  full.text("something");
  EXPECT_THROW(full.close(), std::runtime_error);
}

}  // namespace
}  // namespace cov::report
