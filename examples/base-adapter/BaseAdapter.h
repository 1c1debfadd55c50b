// The minimal adapter between the team and a differential-drive base (docs/ROBOTS.md "The base
// adapter"): it listens to one agent's command_t, turns (v, ω) into wheel speeds, and holds
// the wheels at zero when the last command is older than a timeout. With --simulate-base it
// also plays the base and its localisation: it moves by its own wheels and publishes pose_t
// (docs/ROBOTS.md "Playing the robot").
#pragma once

#include <cov/motion/Kinematics.h>
#include <cov/net/Endpoint.h>
#include <cov/scenario/Scenario.h>

#include <cov/command_t.hpp>
#include <cov/pose_t.hpp>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <random>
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
  /// From when the wheels hold at zero (the last command's arrival + the timeout; -inf
  /// before the first command).
  double holdsFrom() const;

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

/// A differential-drive base moved by its wheels, as a robot's would be: wheel speeds held over
/// an interval move it by the exact unicycle step (cov::unicycleStep, docs/MODEL.md §8) of
/// v = r·(ω_r + ω_l)/2 and ω = r·(ω_r − ω_l)/L, each slowed by the slip factor (1 − slip).
class SimulatedBase {
 public:
  /// @param rtf mission time units per wall second: wheels are per wall second, the pose's
  ///   velocity per time unit
  SimulatedBase(const Pose& start, const BaseGeometry& base, double slip, double rtf);
  /// Holds `wheels` [rad per wall s] for `seconds` wall seconds.
  void drive(const WheelSpeeds& wheels, double seconds);
  const Pose& pose() const { return pose_; }
  /// Its velocity over the last drive [units/time]: v·(cos θ, sin θ) at the pose reached.
  const Vec2& velocity() const { return velocity_; }
  /// The distance travelled since the start [units]: the arcs' lengths.
  double pathLength() const { return path_; }

 private:
  Pose pose_;
  BaseGeometry base_;
  double grip_;  // 1 − slip
  double rtf_;
  Vec2 velocity_{0, 0};
  double path_{0.0};
};

/// What the program is told.
struct AdapterOptions {
  int agent{-1};
  BaseGeometry base;
  double timeout{0.5};  //!< [wall s]
  double rtf{1.0};
  std::string mission{"cov"};
  int queueCapacity{100};
  std::shared_ptr<const net::TeamKey> key;  //!< the team's key, or none
  bool simulateBase{false};  //!< play the base and its localisation (SimulatedBase, pose_t)
  std::uint64_t seed{0};     //!< the team's seed: the start the scenario draws for the robot
  double slip{0.0};          //!< the base moves at (1 − slip) of its wheels' speed
  double poseNoise{0.0};     //!< the published x, y: the base's + N(0, noise²) [units]
};

/// The LCM side: an Endpoint named after the agent's base (`cov-base-<id>`) subscribed to
/// COV_COMMAND with the receivers' checks against the scenario (net::isValid), so a command
/// of another mission, a malformed or forged one is counted and never moves the wheels. With
/// simulateBase, a SimulatedBase driven by the wheels it outputs, whose pose it publishes as
/// the robot's localisation (`cov-robot-<id>`, COV_POSE).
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

  /// simulateBase: drives the base to now with the wheels it held, and publishes its pose
  /// (pose_t: the tick of the command followed, -1 before; present). @return the message.
  const pose_t& publishPose();
  /// simulateBase: the base, driven to the last call of publishPose or onCommand.
  const SimulatedBase* base() const { return base_ ? &*base_ : nullptr; }

 private:
  /// Moves the base over [drivenTo_, now] by the wheels the follower held then.
  void drive(double now);

  net::Endpoint endpoint_;
  CommandFollower follower_;
  Clock now_;
  bool fresh_{false};
  double dt_;
  std::optional<SimulatedBase> base_;
  std::unique_ptr<net::Endpoint> localisation_;
  double drivenTo_{0.0};
  double poseNoise_;
  std::mt19937_64 noise_;
  pose_t poseMsg_;
};

}  // namespace cov::base
