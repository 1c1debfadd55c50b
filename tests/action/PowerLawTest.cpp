#include <cov/action/PowerLaw.h>
#include <gtest/gtest.h>

namespace cov {
namespace {

TEST(VariablePower, FollowsEquationSixAndSaturates) {
  VariablePower p(12e4, 1, 0.0, 3000.0);
  // K = C·I for q = 1: I = 0.005 (a weighted mean error of 2 at B = 1/400) gives 600.
  EXPECT_DOUBLE_EQ(p.power(0.005), 600.0);
  EXPECT_DOUBLE_EQ(p.power(0.025), 3000.0);   // exactly K_max at a mean error of 10
  EXPECT_DOUBLE_EQ(p.power(0.125), 3000.0);   // an uncovered footprint (Λ* = 50) saturates
  EXPECT_DOUBLE_EQ(p.power(-0.01), 0.0);      // over-covered: negative K saturates at K_min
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

}  // namespace
}  // namespace cov
