#include <cov/action/ActionShape.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cov {
namespace {

// ∫σ dμ over the unit disk in polar form: 2∫₀¹ σ(ρ²) ρ dρ (dμ = dx/(πR²)).
double diskMean(const ActionShape& s) {
  const int n = 100000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double rho = (k + 0.5) / n;
    sum += s.value(rho * rho) * rho;
  }
  return 2.0 * sum / n;
}

TEST(ActionShape, BothShapesHaveMeanOneOverTheDisk) {
  EXPECT_NEAR(diskMean(QuadraticShape{}), 1.0, 1e-8);
  EXPECT_NEAR(diskMean(DiskShape{}), 1.0, 1e-12);
}

TEST(ActionShape, QuadraticIsEquationNineteenInTheFootprintMeasure) {
  QuadraticShape q;
  // 3/(πR⁶)(r² − R²)² · πR² = 3(1 − ρ²)²
  EXPECT_DOUBLE_EQ(q.value(0.0), 3.0);
  EXPECT_DOUBLE_EQ(q.value(0.25), 3.0 * 0.75 * 0.75);
  EXPECT_DOUBLE_EQ(q.value(1.0), 0.0);
  EXPECT_DOUBLE_EQ(q.rimValue(), 0.0);
}

TEST(ActionShape, GradientFactorIsMinusTwiceTheSlopeInRhoSquared) {
  QuadraticShape q;
  const double h = 1e-6;
  for (double r2 : {0.1, 0.5, 0.9}) {
    const double slope = (q.value(r2 + h) - q.value(r2 - h)) / (2 * h);
    EXPECT_NEAR(q.gradientFactor(r2), -2.0 * slope, 1e-6);
  }
  EXPECT_DOUBLE_EQ(DiskShape{}.gradientFactor(0.3), 0.0);
  EXPECT_DOUBLE_EQ(DiskShape{}.rimValue(), 1.0);
}

TEST(ActionShape, BothShapesVanishBeyondTheRim) {
  // The footprint loop visits the disk's bounding box and relies on σ = g = 0 for ρ² > 1:
  // without the cut, 3(1 − ρ²)² at ρ² = 2 would be 3, and 12(1 − ρ²) would be −12.
  for (double r2 : {1.0 + 1e-12, 1.5, 2.0}) {
    EXPECT_EQ(QuadraticShape{}.value(r2), 0.0) << r2;
    EXPECT_EQ(QuadraticShape{}.gradientFactor(r2), 0.0) << r2;
    EXPECT_EQ(DiskShape{}.value(r2), 0.0) << r2;
  }
  EXPECT_EQ(DiskShape{}.value(1.0), 1.0);  // the rim itself belongs to the disk
}

TEST(ActionShape, FactoryChoosesByName) {
  EXPECT_EQ(makeActionShape("quadratic")->name(), "quadratic");
  EXPECT_EQ(makeActionShape("disk")->name(), "disk");
  EXPECT_THROW(makeActionShape("square"), std::invalid_argument);
}

}  // namespace
}  // namespace cov
