#include <cov/motion/Kinematics.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cov {

namespace {
// A command within its limits to this relative tolerance is left as it is (bounded()): the
// agent's saturation and cov-sim's check agree on the same numbers, bit for bit.
constexpr double kLimitTolerance = 1e-9;

// |value| / limit, 0 for a zero value (a limit of 0 then stops nothing that does not move).
double ratio(double value, double limit) { return value == 0.0 ? 0.0 : std::abs(value) / limit; }
}  // namespace

double sinc(double a) {
  // Below 1e-4 the next term a⁴/120 is under 1e-18: the series is sin(a)/a to rounding.
  if (std::abs(a) < 1e-4) return 1.0 - a * a / 6.0;
  return std::sin(a) / a;
}

double wrapAngle(double theta) { return std::remainder(theta, 2.0 * kPi); }

Pose unicycleStep(const Pose& pose, const BaseCommand& c, double dt) {
  // docs/MODEL.md §8: the arc of constant curvature, as its chord from the mid-heading.
  const double turn = c.omega * dt;
  const double mid = pose.theta + 0.5 * turn;
  const double chord = c.v * dt * sinc(0.5 * turn);
  Pose out;
  out.p = pose.p + chord * Vec2(std::cos(mid), std::sin(mid));
  out.theta = wrapAngle(pose.theta + turn);
  return out;
}

Kinematics::Kinematics(const KinematicsParams& params, double maxSpeed)
    : params_(params), maxSpeed_(maxSpeed), unicycle_(params.unicycle()) {
  if (!unicycle_ && params.model != KinematicsParams::kSingleIntegrator)
    throw std::invalid_argument("Kinematics: unknown model \"" + params.model + "\"");
  if (!(maxSpeed >= 0.0)) throw std::invalid_argument("Kinematics: max speed must be >= 0");
  if (unicycle_ && !(params.offset > 0.0))
    throw std::invalid_argument("Kinematics: offset must be > 0");
  if (unicycle_ && !(params.omegaMax > 0.0))
    throw std::invalid_argument("Kinematics: omega_max must be > 0");
}

Vec2 Kinematics::controlledPoint(const Pose& pose) const {
  if (!unicycle_) return pose.p;
  return pose.p + params_.offset * Vec2(std::cos(pose.theta), std::sin(pose.theta));
}

BaseCommand Kinematics::command(const Vec2& u, double theta) const {
  if (!unicycle_) return {u.norm(), 0.0};
  const double c = std::cos(theta), s = std::sin(theta);
  BaseCommand out{c * u.x() + s * u.y(), (-s * u.x() + c * u.y()) / params_.offset};
  // One factor for both: the realised ż is u scaled, its direction kept (docs/MODEL.md §8).
  const double over = excess(out);
  if (over > 1.0) {
    out.v /= over;
    out.omega /= over;
  }
  return out;
}

Vec2 Kinematics::velocityAt(const BaseCommand& c, double theta) const {
  const Vec2 heading(std::cos(theta), std::sin(theta));
  const Vec2 normal(-heading.y(), heading.x());
  return c.v * heading + (params_.offset * c.omega) * normal;
}

Vec2 Kinematics::bounded(const Vec2& u) const {
  const double speed = u.norm();
  if (speed > maxSpeed_ * (1.0 + kLimitTolerance)) return u * (maxSpeed_ / speed);
  return u;
}

double Kinematics::excess(const BaseCommand& c) const {
  return std::max(ratio(c.v, maxSpeed_), ratio(c.omega, params_.omegaMax));
}

BaseCommand Kinematics::bounded(const BaseCommand& c) const {
  const double over = excess(c);
  if (!(over > 1.0 + kLimitTolerance)) return c;
  return {c.v / over, c.omega / over};
}

Pose Kinematics::step(const Pose& pose, const Vec2& u, const BaseCommand& c, double dt) const {
  if (unicycle_) return unicycleStep(pose, c, dt);
  Pose out = pose;
  out.p += u * dt;  // ṗ = u (holonomic); D_p = R²
  return out;
}

double Kinematics::distance(const Vec2& u, const BaseCommand& c, double dt) const {
  return unicycle_ ? std::abs(c.v) * dt : u.norm() * dt;
}

double Kinematics::controlledPointMaxSpeed() const {
  return unicycle_ ? std::hypot(maxSpeed_, params_.offset * params_.omegaMax) : maxSpeed_;
}

double Kinematics::stepDeviation(double dt) const {
  return unicycle_ ? controlledPointMaxSpeed() * params_.omegaMax * dt * dt / 2.0 : 0.0;
}

}  // namespace cov
