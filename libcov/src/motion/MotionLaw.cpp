#include <cov/motion/MotionLaw.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cov {

MotionLaw::MotionLaw(const MotionParams& params) : params_(params) {
  std::ostringstream os;
  if (!(params.maxSpeed >= 0.0))
    os << "max_speed=" << params.maxSpeed << " must be >= 0";
  else if (!(params.beta > 0.0))
    os << "beta=" << params.beta << " must be > 0";
  else if (!(params.radius > 0.0))
    os << "radius=" << params.radius << " must be > 0";
  if (!os.str().empty()) throw std::invalid_argument("MotionLaw: " + os.str());
}

MotionCommand MotionLaw::command(const FootprintIntegrals& f, const Vec2& p,
                                 const std::optional<Vec2>& objective) const {
  // eq. (11)'s straight line to the objective (docs/MODEL.md §3).
  std::optional<GlobalPull> pull;
  if (objective) {
    const Vec2 to = *objective - p;
    const double dist = to.norm();
    if (dist > 0.0) pull = GlobalPull{to / dist, dist};
  }
  return command(f, pull);
}

MotionCommand MotionLaw::command(const FootprintIntegrals& f,
                                 const std::optional<GlobalPull>& pull) const {
  MotionCommand c;
  c.varsigma = f.varsigma;
  // ς ≤ 1 whenever Λ ≥ 0 (eq. 12); the clamp keeps |u| ≤ k even for a map driven negative.
  const double sPlus = std::clamp(f.varsigma, 0.0, 1.0);
  c.wLoc = std::pow(sPlus, params_.beta);  // eq. (13)
  c.wGlo = 1.0 - c.wLoc;                   // eq. (14)

  // eq. (9): the direction of ∇_p I (sign of docs/MODEL.md §3: toward the error).
  const double gn = f.gradient.norm();
  if (gn > 0.0 && std::isfinite(gn)) c.uLocHat = f.gradient / gn;

  // eqs. (10)–(11), pointing to the objective (docs/MODEL.md §3).
  if (pull) c.uGlo = std::tanh(2.0 * pull->distance / params_.radius) * pull->direction;

  // eqs. (15)–(16): |u_cov| ≤ W_loc + W_glo = 1, so |u| ≤ k.
  c.u = params_.maxSpeed * (1.0 - sPlus) * (c.wLoc * c.uLocHat + c.wGlo * c.uGlo);
  return c;
}

}  // namespace cov
