#pragma once

#include <memory>
#include <string>

namespace cov {

/// Parameters of a power law; which fields matter depends on `law`.
struct PowerParams {
  std::string law{"variable"};  //!< "variable" (eq. 6) or "constant"
  double C{12e4};               //!< gain of eq. (6), > 0
  int q{1};                     //!< exponent of eq. (6): K ∝ (·)^(2q−1), q ∈ ℕ, q ≥ 1
  double kMin{0.0};             //!< saturation, lower bound of K
  double kMax{3000.0};          //!< saturation, upper bound of K
  double k{500.0};              //!< the constant power ("constant")
};

/// The coverage power K_i of an agent from its weighted footprint error
/// I = ∫_{Ω_i} B·Φ·σ_i·(Λ* − Λ) dμ (eq. 6, footprint measure: docs/MODEL.md §1).
class PowerLaw {
 public:
  virtual ~PowerLaw() = default;
  virtual std::string name() const = 0;    //!< "variable" or the constant, e.g. "500"
  virtual double power(double weightedError) const = 0;
};

/// eq. (6): K = sat_[kMin, kMax]( C·I^(2q−1) ).
class VariablePower final : public PowerLaw {
 public:
  /// @throw std::invalid_argument when C ≤ 0, q < 1 or kMin > kMax.
  VariablePower(double C, int q, double kMin, double kMax);
  std::string name() const override { return "variable"; }
  double power(double weightedError) const override;

 private:
  double c_;
  int exponent_;  // 2q − 1, odd: the sign of I is kept
  double kMin_;
  double kMax_;
};

/// K constant, whatever the error (the paper's comparison, Sims 3 and 4).
class ConstantPower final : public PowerLaw {
 public:
  /// @throw std::invalid_argument when k < 0.
  explicit ConstantPower(double k);
  std::string name() const override;
  double power(double /*weightedError*/) const override { return k_; }

 private:
  double k_;
};

/// @throw std::invalid_argument naming the law or the parameter out of range.
std::unique_ptr<PowerLaw> makePowerLaw(const PowerParams& params);

}  // namespace cov
