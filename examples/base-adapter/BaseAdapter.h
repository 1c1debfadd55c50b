// The minimal adapter between the team and a differential-drive base (docs/ROBOTS.md "The base
// adapter"): it listens to one agent's command_t, turns (v, ω) into wheel speeds, and holds
// the wheels at zero when the last command is older than a timeout.
#pragma once

#include <cov/net/Endpoint.h>
#include <cov/scenario/Scenario.h>

#include <cov/command_t.hpp>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

namespace cov::base {

/// A differential-drive base: the distance between its wheels' contact points and their radius
/// [units, as the scenario's].
struct BaseGeometry {
  double wheelBase{0.0};    //!< L
  double wheelRadius{0.0};  //!< r
};

/// Angular speeds of the wheels [rad per time unit; rad/s at rtf 1 with the scenario in s].
struct WheelSpeeds {
  double right{0.0};
  double left{0.0};
};

/// The wheels of forward speed v [units/time] and turn rate ω [rad/time], counter-clockwise
/// positive: ω_r = (v + ω·L/2)/r, ω_l = (v − ω·L/2)/r.
WheelSpeeds wheelSpeeds(double v, double omega, const BaseGeometry& base);

/// One agent's commands followed over wall time: the newest command's wheels until it is older
/// than `timeout`, then zero. Time is the caller's monotonic clock [s].
class CommandFollower {
 public:
  /// @param rtf mission time units per wall second (the team's --rtf): wheels in rad/s
  CommandFollower(int agent, const BaseGeometry& base, double timeout, double rtf = 1.0);

  /// Takes `m`'s (v, ω) (docs/ROBOTS.md "What the base receives"), received at `now`, unless
  /// it is another agent's or of a tick before the newest taken (a late copy). @return whether
  /// it was taken.
  bool take(const command_t& m, double now);

  struct Output {
    WheelSpeeds wheels;     //!< zero while holding
    bool holding{true};     //!< no command yet, or the last is older than the timeout
    std::int64_t tick{-1};  //!< the tick of the command followed (-1: none yet)
  };
  /// What the wheels do at `now`.
  Output at(double now) const;

  double timeout() const { return timeout_; }

 private:
  int agent_;
  BaseGeometry base_;
  double timeout_;
  double rtf_;
  WheelSpeeds wheels_;
  std::int64_t tick_{-1};
  double takenAt_{0.0};
};

/// One line of the adapter's output (docs/ROBOTS.md "The base adapter"):
/// `wheels RIGHT LEFT run|hold TICK` (RIGHT, LEFT in rad/s, %.9g).
void writeLine(std::FILE* out, const CommandFollower::Output& o);

/// What the program is told.
struct AdapterOptions {
  int agent{-1};
  BaseGeometry base;
  double timeout{0.5};  //!< [wall s]
  double rtf{1.0};
  std::string mission{"cov"};
  int queueCapacity{100};
  std::shared_ptr<const net::TeamKey> key;  //!< the team's key, or none
};

/// The LCM side: an Endpoint named after the agent's base (`cov-base-<id>`) subscribed to
/// COV_COMMAND with the receivers' checks against the scenario (net::isValid), so a command
/// of another mission, a malformed or forged one is counted and never moves the wheels.
class BaseAdapter {
 public:
  using Clock = std::function<double()>;
  /// @param now the monotonic clock [s] (net::nowSeconds; a test's own)
  BaseAdapter(lcm::LCM& lcm, const Scenario& scenario, const AdapterOptions& o, Clock now);

  /// Called on every command that passed the checks.
  void onCommand(const command_t& m);
  /// The wheels now. `fresh()` says whether a command was taken since the last call.
  CommandFollower::Output output() const { return follower_.at(now_()); }
  bool fresh() {
    const bool f = fresh_;
    fresh_ = false;
    return f;
  }
  const net::Counters& counters() const { return endpoint_.counters(); }

 private:
  net::Endpoint endpoint_;
  CommandFollower follower_;
  Clock now_;
  bool fresh_{false};
};

}  // namespace cov::base
