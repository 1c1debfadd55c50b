// How far ahead of a receiver's own position in the mission a message may be
// (docs/ARCHITECTURE.md "Messages").
#pragma once

#include <cov/net/NodeOptions.h>

#include <algorithm>
#include <cstdint>

namespace cov::net {

/// Ticks a message (a step, a keyframe, objectives) may name past the receiver's position.
inline constexpr std::int64_t kTicksAhead = 64;
/// Lockstep has no pace of its own: the fastest a mission is taken to go while a receiver
/// hears nothing [ticks per wall second] (this machine runs lockstep at about 1500).
inline constexpr double kLockstepMaxTickRate = 1e4;

/// A receiver's own position (the newest tick it took from cov-sim) and the window of ticks a
/// message may name ahead of it. Nothing is buffered for a tick outside the window, so a
/// forged far-future message is refused instead of held (docs/ARCHITECTURE.md "Messages").
class TickWindow {
 public:
  /// `ticksPerSecond`: the mission's pace (realtime rtf/dt; lockstep kLockstepMaxTickRate).
  explicit TickWindow(double ticksPerSecond) : rate_(ticksPerSecond) {}
  /// The pace of a node told `o` in a scenario of step `dt`.
  static TickWindow of(const NodeOptions& o, double dt) {
    return TickWindow(o.mode == Mode::kRealtime ? o.rtf / dt : kLockstepMaxTickRate);
  }

  /// The receiver took tick `tick` at `now` [s, steady]; the position only moves forward.
  void reached(std::int64_t tick, double now) {
    if (tick <= position_) return;
    position_ = tick;
    movedAt_ = now;
  }
  std::int64_t position() const { return position_; }  //!< -1 before the first tick

  /// A message about `tick`: any before the first tick, else at most kTicksAhead past the
  /// position.
  bool admits(std::int64_t tick) const { return position_ < 0 || tick <= position_ + kTicksAhead; }
  /// A tick_t: the window also grows at twice the mission's pace with the wall time since the
  /// position last moved, so a receiver cut off for a while (loss, a partition, a stop) takes
  /// the mission's tick again.
  bool admitsTick(std::int64_t tick, double now) const {
    if (admits(tick)) return true;
    const double grown = 2.0 * rate_ * std::max(0.0, now - movedAt_);
    return static_cast<double>(tick - position_ - kTicksAhead) <= grown;
  }

 private:
  double rate_;
  std::int64_t position_{-1};
  double movedAt_{0.0};
};

}  // namespace cov::net
