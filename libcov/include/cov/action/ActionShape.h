#pragma once

#include <cov/util/Registry.h>

#include <algorithm>
#include <memory>
#include <string>

namespace cov {

/// The normalised action σ_i(r) of an agent of coverage radius R (Section II-A).
///
/// Written in ρ² = r²/R² ∈ [0, 1] and scaled to mean 1 over the full disk, because every
/// footprint integral is taken with the measure dμ = dx/(πR²) (docs/MODEL.md §1). At the
/// domain's edge the footprint integrator renormalises σ so that ∫_{Ω∩D_x} σ dμ = 1.
class ActionShape {
 public:
  virtual ~ActionShape() = default;
  virtual std::string name() const = 0;

  /// σ at ρ² ≥ 0: 0 beyond the rim (ρ² > 1), so that a loop over the disk's bounding box
  /// needs no test of its own.
  virtual double value(double rho2) const = 0;

  /// g(ρ²) with ∂σ(|x − p|)/∂p = g(ρ²)·(x − p)/R² inside the disk: g = −2·dσ/d(ρ²); 0 beyond
  /// the rim.
  virtual double gradientFactor(double rho2) const = 0;

  /// σ just inside the rim (ρ → 1⁻). A shape that jumps to 0 at the rim (the disk) moves
  /// the footprint's boundary with p, adding ∮ f·n ds/(πR²)·rimValue() to ∇_p ∫ f σ dμ.
  virtual double rimValue() const = 0;
};

/// eq. (19): σ = 3/(πR⁶)(r² − R²)², in the footprint measure σ = 3(1 − ρ²)² (docs/MODEL.md §1).
class QuadraticShape final : public ActionShape {
 public:
  static constexpr const char* kName = "quadratic";
  std::string name() const override { return kName; }
  double value(double rho2) const override {
    const double u = std::max(1.0 - rho2, 0.0);
    return 3.0 * u * u;
  }
  // dσ/dρ² = −6(1 − ρ²), so g = 12(1 − ρ²): ∂σ/∂p = 12(R² − r²)(x − p)/R⁴ (docs/MODEL.md §3).
  double gradientFactor(double rho2) const override { return 12.0 * std::max(1.0 - rho2, 0.0); }
  double rimValue() const override { return 0.0; }
};

/// A constant action over the disk (a lawn mower): σ = 1 in the footprint measure.
class DiskShape final : public ActionShape {
 public:
  static constexpr const char* kName = "disk";
  std::string name() const override { return kName; }
  double value(double rho2) const override { return rho2 <= 1.0 ? 1.0 : 0.0; }
  double gradientFactor(double /*rho2*/) const override { return 0.0; }
  double rimValue() const override { return 1.0; }
};

using ShapeMaker = std::unique_ptr<ActionShape> (*)();
/// The shapes a scenario names ([<class>] shape).
const Registry<ShapeMaker>& actionShapes();

/// The shape named `name` in actionShapes().
/// @throw std::invalid_argument naming the unknown shape and the known ones.
std::unique_ptr<ActionShape> makeActionShape(const std::string& name);

}  // namespace cov
