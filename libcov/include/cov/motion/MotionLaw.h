#pragma once

#include <cov/core/Types.h>
#include <cov/motion/Footprint.h>

#include <optional>

namespace cov {

/// Parameters of the motion law of one agent.
struct MotionParams {
  double maxSpeed{3.0};  //!< k_i of eq. (16) [units/time]
  double beta{0.2};      //!< β of eqs. (13)–(14), > 0
  double radius{10.0};   //!< R, used by k_G of eq. (10) [units]
};

/// Where the objective lies from the agent: a unit direction and a distance d [units].
struct GlobalPull {
  Vec2 direction{0, 0};
  double distance{0.0};
};

/// The motion command and its parts, as Fig. 3 plots them.
struct MotionCommand {
  Vec2 u{0, 0};          //!< u_i of eq. (16) [units/time]
  Vec2 uLocHat{0, 0};    //!< û_loc, eq. (9): unit or zero
  Vec2 uGlo{0, 0};       //!< u_glo, eq. (11) with docs/MODEL.md §3's sign: |u_glo| ≤ 1
  double wLoc{0.0};      //!< W_loc, eq. (13)
  double wGlo{1.0};      //!< W_glo, eq. (14)
  double varsigma{0.0};  //!< ς, eq. (12)
  bool avoiding{false};  //!< the safety filter changed u (docs/MODEL.md §9)
};

/// eqs. (8)–(16) with the signs of docs/MODEL.md §3.
class MotionLaw {
 public:
  /// @throw std::invalid_argument when maxSpeed < 0, beta ≤ 0 or radius ≤ 0.
  explicit MotionLaw(const MotionParams& params);
  const MotionParams& params() const { return params_; }

  /// The command at p from the footprint's integrals and the objective (none: u_glo = 0).
  MotionCommand command(const FootprintIntegrals& f, const Vec2& p,
                        const std::optional<Vec2>& objective) const;
  /// The same with the objective's direction and distance given (around obstacles, the
  /// descent of its geodesic field, docs/MODEL.md §10): u_glo = tanh(2d/R)·direction.
  MotionCommand command(const FootprintIntegrals& f, const std::optional<GlobalPull>& pull) const;

 private:
  MotionParams params_;
};

}  // namespace cov
