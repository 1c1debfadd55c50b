#include "BaseAdapter.h"

#include <cov/net/Channels.h>
#include <cov/net/Messages.h>

#include <cinttypes>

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

BaseAdapter::BaseAdapter(lcm::LCM& lcm, const Scenario& scenario, const AdapterOptions& o,
                         Clock now)
    : endpoint_(lcm, o.mission, "cov-base-" + std::to_string(o.agent), o.queueCapacity, o.key),
      follower_(o.agent, o.base, o.timeout, o.rtf),
      now_(std::move(now)) {
  const net::MessageLimits limits = net::messageLimits(scenario, *scenario.buildDomain());
  endpoint_.subscribe<command_t>(net::kCommandChannel, &BaseAdapter::onCommand, this, limits);
}

void BaseAdapter::onCommand(const command_t& m) {
  if (follower_.take(m, now_())) fresh_ = true;
}

}  // namespace cov::base
