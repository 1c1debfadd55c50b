// How an agent's base moves: the last stage of the per-step pipeline (docs/ARCHITECTURE.md
// "One agent's step"), the kinematics of docs/MODEL.md §8.
#pragma once

#include <cov/core/Types.h>

#include <string>

namespace cov {

/// An agent's pose in the world frame: the body's reference point p (for a differential
/// drive, the middle of the wheel axle) and its heading θ [rad], x axis = 0, counter-clockwise.
struct Pose {
  Vec2 p{0, 0};
  double theta{0.0};
};

/// What a robot's base controller receives (command_t v, omega): forward speed v
/// [units/time] along the heading and turn rate ω [rad/time].
struct BaseCommand {
  double v{0.0};
  double omega{0.0};
};

/// The kinematics of one class (docs/MODEL.md §8).
struct KinematicsParams {
  static constexpr const char* kSingleIntegrator = "single_integrator";
  static constexpr const char* kUnicycle = "unicycle";
  std::string model{kSingleIntegrator};  //!< kSingleIntegrator or kUnicycle
  double offset{0.5};    //!< ℓ: the controlled point z = p + ℓ·(cos θ, sin θ) [units], > 0
  double omegaMax{2.0};  //!< |ω| ≤ ω_max [rad/time], > 0
  bool unicycle() const { return model == kUnicycle; }
};

/// The single integrator ṗ = u of the paper (the controlled point z is p), or the unicycle
/// ṗ = v·(cos θ, sin θ), θ̇ = ω driven through the near-identity diffeomorphism of the point
/// z ahead of p (docs/MODEL.md §8). Stateless: copies are cheap, every call is O(1).
class Kinematics {
 public:
  /// @throw std::invalid_argument on an unknown model, offset ≤ 0 or omegaMax ≤ 0 (unicycle),
  /// or maxSpeed < 0.
  Kinematics(const KinematicsParams& params, double maxSpeed);
  const KinematicsParams& params() const { return params_; }
  bool unicycle() const { return unicycle_; }

  /// z, the point the motion law drives and where the footprint is centred: p for the single
  /// integrator, p + ℓ·(cos θ, sin θ) for the unicycle.
  Vec2 controlledPoint(const Pose& pose) const;
  /// The base command that realises u at z from heading θ: single integrator v = |u|, ω = 0;
  /// unicycle v = cos θ·u_x + sin θ·u_y, ω = (−sin θ·u_x + cos θ·u_y)/ℓ, both scaled by one
  /// factor so that |v| ≤ max_speed and |ω| ≤ ω_max (ż then stays parallel to u).
  BaseCommand command(const Vec2& u, double theta) const;
  /// The inverse for the unicycle: the velocity ż = v·(cos θ, sin θ) + ℓω·(−sin θ, cos θ)
  /// a base command gives z at heading θ (u itself when command() did not saturate).
  Vec2 velocityAt(const BaseCommand& c, double theta) const;
  /// A received command brought within the limits (a robot's base never exceeds them):
  /// the single integrator's u to |u| ≤ max_speed, the unicycle's (v, ω) by one factor, as
  /// command() does. A command already within them (to 1e-9) is returned unchanged.
  Vec2 bounded(const Vec2& u) const;
  BaseCommand bounded(const BaseCommand& c) const;
  /// The pose after dt of u (single integrator: p + u·dt, θ unchanged) or of the base command
  /// held over dt (unicycle: unicycleStep, the exact solution).
  Pose step(const Pose& pose, const Vec2& u, const BaseCommand& c, double dt) const;
  /// The distance the body travels over that step: |u|·dt, or the arc length |v|·dt.
  double distance(const Vec2& u, const BaseCommand& c, double dt) const;
  /// The controlled point's top speed: max_speed for the single integrator; the corner of
  /// the unicycle's box |v| ≤ max_speed, ℓ|ω| ≤ ℓ·ω_max, √(max_speed² + ℓ²ω_max²).
  double controlledPointMaxSpeed() const;
  /// The most z strays over a step of dt from the straight segment of its initial velocity:
  /// ż turns with the robot, |ż(t) − ż(0)| ≤ |ż|·|ω|·t, so at most
  /// controlledPointMaxSpeed()·ω_max·dt²/2 (docs/MODEL.md §9); 0 for the single integrator.
  double stepDeviation(double dt) const;

 private:
  /// max(|v|/max_speed, |ω|/ω_max): above 1 the command exceeds a limit (inf for a limit 0).
  double excess(const BaseCommand& c) const;

  KinematicsParams params_;
  double maxSpeed_;
  bool unicycle_;
};

/// The exact pose of a unicycle after holding (v, ω) for dt from `pose`: θ' = θ + ωdt and
/// p' = p + v·dt·sinc(ωdt/2)·(cos(θ + ωdt/2), sin(θ + ωdt/2)) (the chord of the arc), with the
/// straight line p + v·dt·(cos θ, sin θ) as ωdt → 0 reached continuously (a series for sinc).
/// θ' is wrapped to [−π, π].
Pose unicycleStep(const Pose& pose, const BaseCommand& c, double dt);

/// sin(a)/a, 1 at a = 0, accurate to rounding for every a (a series where |a| < 1e-4).
double sinc(double a);

/// θ wrapped to [−π, π] (IEEE remainder by 2π).
double wrapAngle(double theta);

}  // namespace cov
