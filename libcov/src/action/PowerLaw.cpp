#include <cov/action/PowerLaw.h>
#include <cov/util/Numbers.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cov {

VariablePower::VariablePower(double C, int q, double kMin, double kMax)
    : c_(C), exponent_(2 * q - 1), kMin_(kMin), kMax_(kMax) {
  std::ostringstream os;
  if (!(C > 0.0) || !std::isfinite(C))
    os << "C=" << C << " must be > 0";
  else if (q < 1)
    os << "q=" << q << " must be an integer >= 1";
  else if (!(kMin <= kMax))
    os << "K_min=" << kMin << " must be <= K_max=" << kMax;
  if (!os.str().empty()) throw std::invalid_argument("VariablePower: " + os.str());
}

double VariablePower::power(double weightedError) const {
  // eq. (6): K = C·I^(2q−1); the exponent is odd, so an over-covered footprint (I < 0) asks
  // for negative power, which the saturation turns into K_min.
  double p = weightedError;
  for (int i = 1; i < exponent_; ++i) p *= weightedError;
  return std::clamp(c_ * p, kMin_, kMax_);
}

ConstantPower::ConstantPower(double k) : k_(k) {
  if (!(k >= 0.0) || !std::isfinite(k)) {
    std::ostringstream os;
    os << "ConstantPower: K=" << k << " must be >= 0";
    throw std::invalid_argument(os.str());
  }
}

std::string ConstantPower::name() const { return shortestText(k_); }

const Registry<PowerLawMaker>& powerLaws() {
  static const Registry<PowerLawMaker> laws(
      "power law",
      {{kVariableLaw, "K = C·I^(2q−1) from the footprint's error, within [K_min, K_max], eq. (6)",
        [](const PowerParams& p) -> std::unique_ptr<PowerLaw> {
          return std::make_unique<VariablePower>(p.C, p.q, p.kMin, p.kMax);
        }},
       {kConstantLaw, "K fixed (key K), whatever the error (the paper's comparison)",
        [](const PowerParams& p) -> std::unique_ptr<PowerLaw> {
          return std::make_unique<ConstantPower>(p.k);
        }}});
  return laws;
}

std::unique_ptr<PowerLaw> makePowerLaw(const PowerParams& params) {
  return powerLaws().at(params.law).make(params);
}

std::string powerSettingName(const PowerParams& params) { return makePowerLaw(params)->name(); }

std::optional<PowerParams> powerSettingFromName(const std::string& name, const PowerParams& base) {
  PowerParams p = base;
  if (name == kVariableLaw) {
    p.law = kVariableLaw;
    return p;
  }
  const std::optional<double> k = numberFromText(name);
  if (!k || !(*k >= 0.0)) return std::nullopt;
  p.law = kConstantLaw;
  p.k = *k + 0.0;  // "-0" is the setting "0"
  return p;
}

}  // namespace cov
