#include <cov/action/PowerLaw.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace cov {
namespace {

TEST(VariablePower, FollowsEquationSixAndSaturates) {
  VariablePower p(12e4, 1, 0.0, 3000.0);
  // K = C·I for q = 1: I = 0.005 (a weighted mean error of 2 at B = 1/400) gives 600.
  EXPECT_DOUBLE_EQ(p.power(0.005), 600.0);
  EXPECT_DOUBLE_EQ(p.power(0.025), 3000.0);  // exactly K_max at a mean error of 10
  EXPECT_DOUBLE_EQ(p.power(0.125), 3000.0);  // an uncovered footprint (Λ* = 50) saturates
  EXPECT_DOUBLE_EQ(p.power(-0.01), 0.0);     // over-covered: negative K saturates at K_min
  EXPECT_DOUBLE_EQ(p.power(0.0), 0.0);
}

TEST(VariablePower, HigherQUsesTheOddPower) {
  VariablePower p(1e6, 2, -1e9, 1e9);  // K = C·I³
  EXPECT_NEAR(p.power(0.01), 1.0, 1e-12);
  EXPECT_NEAR(p.power(-0.02), -8.0, 1e-12);  // the sign of the error is kept
}

TEST(VariablePower, RejectsBadParameters) {
  EXPECT_THROW(VariablePower(0.0, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(VariablePower(1.0, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(VariablePower(1.0, 1, 5, 1), std::invalid_argument);
}

TEST(ConstantPower, IgnoresTheErrorAndNamesItsValue) {
  ConstantPower p(500.0);
  EXPECT_DOUBLE_EQ(p.power(0.125), 500.0);
  EXPECT_DOUBLE_EQ(p.power(-1.0), 500.0);
  EXPECT_EQ(p.name(), "500");
  EXPECT_THROW(ConstantPower(-1.0), std::invalid_argument);
}

TEST(PowerLaw, FactoryChoosesByName) {
  PowerParams v;
  EXPECT_EQ(makePowerLaw(v)->name(), "variable");
  PowerParams c;
  c.law = "constant";
  c.k = 300.0;
  EXPECT_DOUBLE_EQ(makePowerLaw(c)->power(1.0), 300.0);
  PowerParams bad;
  bad.law = "varaible";
  EXPECT_THROW(makePowerLaw(bad), std::invalid_argument);
}

PowerParams constant(double k) {
  PowerParams p;
  p.law = "constant";
  p.k = k;
  return p;
}

TEST(PowerSettingName, IsExactWhereSixDigitsWereNot) {
  EXPECT_EQ(powerSettingName(PowerParams{}), "variable");
  EXPECT_EQ(powerSettingName(constant(500.0)), "500");
  // Six significant digits wrote both K = 1000000 and K = 1000001 as "1e+06", and 333.3333
  // as "333.333". The shortest exact text tells them apart.
  EXPECT_EQ(powerSettingName(constant(1000000.0)), "1e+06");
  EXPECT_EQ(powerSettingName(constant(1000001.0)), "1000001");
  EXPECT_EQ(powerSettingName(constant(333.3333)), "333.3333");
  EXPECT_EQ(powerSettingName(constant(0.1)), "0.1");
  EXPECT_EQ(powerSettingName(constant(0.0)), "0");
  EXPECT_EQ(ConstantPower(333.3333).name(), "333.3333");  // the law's own name is the same
  EXPECT_THROW(powerSettingName(constant(-1.0)), std::invalid_argument);
}

TEST(PowerSettingName, ReadsBackToTheSameSetting) {
  PowerParams base;
  base.C = 5e4;
  base.kMax = 2000.0;
  const auto variable = powerSettingFromName("variable", base);
  ASSERT_TRUE(variable);
  EXPECT_EQ(variable->law, "variable");
  EXPECT_EQ(variable->C, 5e4);  // the rest of the setting comes from the base
  EXPECT_EQ(variable->kMax, 2000.0);
  const auto k = powerSettingFromName("333.3333", base);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->law, "constant");
  EXPECT_EQ(k->k, 333.3333);
  EXPECT_EQ(k->kMax, 2000.0);
  for (const char* bad : {"", "Variable", "-1", "500x", "nan", "inf", "1e400", "K500"})
    EXPECT_FALSE(powerSettingFromName(bad)) << bad;

  // Name, read back, name again: the same double bit for bit and the same name, for edge
  // values and for random ones over the whole range of non-negative finite doubles.
  std::vector<double> values{0.0,
                             1e-300,
                             5e-324,
                             0.1,
                             1.0 / 3.0,
                             333.3333,
                             1e6,
                             1e6 + 1,
                             1e15 + 1,
                             9007199254740993.0,
                             std::numeric_limits<double>::max()};
  std::mt19937_64 rng(42);
  while (values.size() < 20000) {
    const std::uint64_t bits = rng() >> 1;  // sign bit 0
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  for (const double v : values) {
    const std::string name = powerSettingName(constant(v));
    const auto back = powerSettingFromName(name);
    ASSERT_TRUE(back) << name;
    ASSERT_EQ(std::memcmp(&back->k, &v, sizeof v), 0) << name;
    ASSERT_EQ(powerSettingName(*back), name);
  }
}

}  // namespace
}  // namespace cov
