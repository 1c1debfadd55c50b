#pragma once

#include <cov/util/Registry.h>

#include <memory>
#include <optional>
#include <string>

namespace cov {

/// The power laws' names, as PowerParams::law and a scenario's `power` key give them.
inline constexpr const char* kVariableLaw = "variable";
inline constexpr const char* kConstantLaw = "constant";

/// Parameters of a power law; which fields matter depends on `law`.
struct PowerParams {
  std::string law{kVariableLaw};  //!< a name in powerLaws()
  double C{12e4};                 //!< gain of eq. (6), > 0
  int q{1};                       //!< exponent of eq. (6): K ∝ (·)^(2q−1), q ∈ ℕ, q ≥ 1
  double kMin{0.0};               //!< saturation, lower bound of K
  double kMax{3000.0};            //!< saturation, upper bound of K
  double k{500.0};                //!< the constant power ("constant")
};

/// The coverage power K_i of an agent from its weighted footprint error
/// I = ∫_{Ω_i} B·Φ·σ_i·(Λ* − Λ) dμ (eq. 6, footprint measure: docs/MODEL.md §1).
class PowerLaw {
 public:
  virtual ~PowerLaw() = default;
  /// The name of the setting: "variable", or the constant K as shortestText() writes it.
  virtual std::string name() const = 0;
  virtual double power(double weightedError) const = 0;
};

/// eq. (6): K = sat_[kMin, kMax]( C·I^(2q−1) ).
class VariablePower final : public PowerLaw {
 public:
  /// @throw std::invalid_argument when C ≤ 0, q < 1 or kMin > kMax.
  VariablePower(double C, int q, double kMin, double kMax);
  std::string name() const override { return kVariableLaw; }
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

using PowerLawMaker = std::unique_ptr<PowerLaw> (*)(const PowerParams&);
/// The power laws a scenario names ([<class>] power).
const Registry<PowerLawMaker>& powerLaws();

/// The law params.law names in powerLaws(), with its parameters.
/// @throw std::invalid_argument naming the law or the parameter out of range.
std::unique_ptr<PowerLaw> makePowerLaw(const PowerParams& params);

/// The name of a power setting, which identifies it in [compare], --power, file names and
/// summary.json: "variable", or the constant K in the shortest text that reads back to the
/// same double ("500", "333.3333", "1000001", "1e+06"). powerSettingFromName() reads it back.
/// @throw std::invalid_argument as makePowerLaw.
std::string powerSettingName(const PowerParams& params);

/// The setting a name stands for: "variable" is `base` with the variable law, a number K ≥ 0
/// is `base` with the constant law and k = K; nothing for any other text.
std::optional<PowerParams> powerSettingFromName(const std::string& name,
                                                const PowerParams& base = {});

}  // namespace cov
