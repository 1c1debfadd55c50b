#include "BaseAdapter.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Messages.h>
#include <cov/net/ProcessNames.h>

#include <cinttypes>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cov::base {

WheelSpeeds wheelSpeeds(double v, double omega, const BaseGeometry& base) {
  const double turn = omega * base.wheelBase / 2.0;
  return {(v + turn) / base.wheelRadius, (v - turn) / base.wheelRadius};
}

CommandFollower::CommandFollower(int agent, const BaseGeometry& base, double timeout, double rtf)
    : agent_(agent), base_(base), timeout_(timeout), rtf_(rtf) {}

bool CommandFollower::take(const command_t& m, double now) {
  if (m.agent != agent_ || m.tick < tick_) return false;
  // Per wall second: a time unit lasts 1/rtf s.
  wheels_ = wheelSpeeds(m.v * rtf_, m.omega * rtf_, base_);
  tick_ = m.tick;
  takenAt_ = now;
  return true;
}

double CommandFollower::holdsFrom() const {
  return tick_ < 0 ? -std::numeric_limits<double>::infinity() : takenAt_ + timeout_;
}

CommandFollower::Output CommandFollower::at(double now) const {
  Output o;
  o.tick = tick_;
  o.holding = tick_ < 0 || now - takenAt_ > timeout_;
  if (!o.holding) o.wheels = wheels_;
  return o;
}

void writeLine(std::FILE* out, const CommandFollower::Output& o) {
  std::fprintf(out, "wheels %.9g %.9g %s %" PRId64 "\n", o.wheels.right, o.wheels.left,
               o.holding ? "hold" : "run", o.tick);
  std::fflush(out);
}

SimulatedBase::SimulatedBase(const Pose& start, const BaseGeometry& base, double slip, double rtf)
    : pose_(start), base_(base), grip_(1.0 - slip), rtf_(rtf) {}

void SimulatedBase::drive(const WheelSpeeds& wheels, double seconds) {
  // The body's (v, ω) per wall second; held over `seconds`, the exact arc.
  const BaseCommand c{grip_ * base_.wheelRadius * (wheels.right + wheels.left) / 2.0,
                      grip_ * base_.wheelRadius * (wheels.right - wheels.left) / base_.wheelBase};
  pose_ = unicycleStep(pose_, c, seconds);
  path_ += std::abs(c.v) * seconds;
  velocity_ = (c.v / rtf_) * Vec2(std::cos(pose_.theta), std::sin(pose_.theta));
}

BaseAdapter::BaseAdapter(lcm::LCM& lcm, const Scenario& scenario, const AdapterOptions& o,
                         Clock now)
    : endpoint_(lcm, o.mission, "cov-base-" + std::to_string(o.agent), o.queueCapacity, o.key),
      follower_(o.agent, o.base, o.timeout, o.rtf),
      now_(std::move(now)),
      dt_(scenario.dt),
      poseNoise_(o.poseNoise),
      noise_(o.seed ^ static_cast<std::uint64_t>(o.agent)) {
  const auto domain = scenario.buildDomain();
  const net::MessageLimits limits = net::messageLimits(scenario, *domain);
  endpoint_.subscribe<command_t>(net::kCommandChannel, &BaseAdapter::onCommand, this, limits);
  if (!o.simulateBase) return;
  const auto k = static_cast<std::size_t>(o.agent);
  if (!teamKinematics(scenario)[k].unicycle())
    throw std::invalid_argument("--simulate-base: agent " + std::to_string(o.agent) +
                                "'s class is a single integrator; a differential-drive base "
                                "needs kinematics = unicycle");
  // Where the team starts the robot: the scenario's draw for the team's seed.
  base_.emplace(teamPoses(scenario, *domain, o.seed)[k], o.base, o.slip, o.rtf);
  localisation_ = std::make_unique<net::Endpoint>(lcm, o.mission, net::robotName(o.agent),
                                                  o.queueCapacity, o.key);
  drivenTo_ = now_();
  poseMsg_.agent = o.agent;
  poseMsg_.present = true;
}

void BaseAdapter::drive(double now) {
  if (!base_ || now <= drivenTo_) return;
  // The wheels followed from drivenTo_ until the follower's timeout, zero after it.
  const CommandFollower::Output o = follower_.at(drivenTo_);
  const double until = o.holding ? drivenTo_ : std::min(now, follower_.holdsFrom());
  if (until > drivenTo_) base_->drive(o.wheels, until - drivenTo_);
  if (until < now) base_->drive(WheelSpeeds{}, now - until);  // held: still
  drivenTo_ = now;
}

void BaseAdapter::onCommand(const command_t& m) {
  const double now = now_();
  drive(now);  // the wheels held until this command came
  if (follower_.take(m, now)) fresh_ = true;
}

const pose_t& BaseAdapter::publishPose() {
  drive(now_());
  const Pose& p = base_->pose();
  std::normal_distribution<double> n(0.0, 1.0);
  const double ex = poseNoise_ > 0.0 ? poseNoise_ * n(noise_) : 0.0;
  const double ey = poseNoise_ > 0.0 ? poseNoise_ * n(noise_) : 0.0;
  pose_t& m = poseMsg_;
  m.tick = follower_.at(drivenTo_).tick;
  m.t = m.tick < 0 ? 0.0 : static_cast<double>(m.tick) * dt_;
  m.x = p.p.x() + ex;
  m.y = p.p.y() + ey;
  m.theta = p.theta;
  m.vx = base_->velocity().x();
  m.vy = base_->velocity().y();
  m.path_length = base_->pathLength();
  localisation_->publish(net::kPoseChannel, m);
  return m;
}

}  // namespace cov::base
