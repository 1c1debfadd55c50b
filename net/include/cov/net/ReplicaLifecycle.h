#pragma once

#include <cov/net/NodeOptions.h>

#include <algorithm>
#include <cstdint>

namespace cov::net {

/// How often a process says it is alive (status_t) [s]: often while it waits for the mission
/// to start, so that cov-sim sees the team ready quickly, then at a relaxed pace.
constexpr double kHeartbeatWaiting = 0.05;
constexpr double kHeartbeatRunning = 0.5;
/// A process not heard from (heartbeat, tick or objectives) for this long is gone [s]: six
/// running heartbeats missed (docs/ARCHITECTURE.md "Restarts").
constexpr double kGoneAfter = 3.0;
/// How often a process that waits for a keyframe asks for one again (repair_t KEYFRAME) [s],
/// and how often a keeper answers such requests at most.
constexpr double kKeyframeRequestEvery = 0.2;
constexpr double kKeyframeAnswerEvery = 0.1;

/// When a peer process was last heard from: gone after kGoneAfter without a word. Starts as
/// just heard, so a process that starts gives its peers kGoneAfter to show up.
class PeerWatch {
 public:
  explicit PeerWatch(double now) : last_(now) {}
  void heard(double now) { last_ = now; }
  bool gone(double now) const { return now - last_ > kGoneAfter; }
  double silentFor(double now) const { return now - last_; }

 private:
  double last_;
};

/// The lockstep deadline of one wait (the deltas of a step, the objectives of a tick): the
/// clock starts the first time a tick is waited for.
class DeadlineWatch {
 public:
  /// Whether `tick` has been waited for longer than `deadline` seconds at `now`.
  bool expired(std::int64_t tick, double now, double deadline) {
    if (tick != tick_) {
      tick_ = tick;
      since_ = now;
      return false;
    }
    return now - since_ > deadline;
  }

 private:
  std::int64_t tick_{-1};
  double since_{0.0};
};

/// What cov-agent and cov-coordinator, the processes that keep a map replica in step with
/// the mission, share around their own work: the heartbeat and the end of the mission.
/// Holds a reference to the owner's options, so it lives inside its owner.
class ReplicaLifecycle {
 public:
  explicit ReplicaLifecycle(const NodeOptions& options) : options_(options) {}

  void started() { started_ = true; }  //!< the first tick was seen
  bool isStarted() const { return started_; }

  /// The mission is over (cov-sim's last tick or its DONE/STOPPED status); idempotent.
  void end(double now) {
    if (ended_) return;
    ended_ = true;
    endedAt_ = now;
  }
  bool ended() const { return ended_; }
  /// Lockstep, past the end's allowance: waits for lost deltas must give up.
  bool forcingEnd() const { return forcing_; }

  bool heartbeatDue(double now) const {
    return now - lastHeartbeat_ >= (started_ ? kHeartbeatRunning : kHeartbeatWaiting);
  }
  void heartbeatSent(double now) { lastHeartbeat_ = now; }

  /// Lockstep ends with the last tick applied, `drain` seconds later (it lingers to answer
  /// the repair requests of those still missing something, docs/ARCHITECTURE.md "Repair"); a
  /// process still catching up gets the deadline to do so, then makes a last pass
  /// (`forcedPass`, with forcingEnd() true) without what is missing. Realtime waits `drain`
  /// for late deltas, and while deltas it knows it misses are being asked for
  /// (`awaitingRepair`) up to the deadline, as a lockstep wait does. Both then apply what is
  /// due (`applyDue`).
  /// @return whether the process is done
  template <class ForcedPass, class ApplyDue>
  bool finish(double now, bool lastTickApplied, bool awaitingRepair, ForcedPass forcedPass,
              ApplyDue applyDue) {
    if (!ended_) return false;
    const bool lockstep = options_.mode == Mode::kLockstep;
    if (lockstep && lastTickApplied) return now - endedAt_ >= options_.drain;
    const double allowance =
        lockstep || awaitingRepair ? std::max(options_.drain, options_.deadline) : options_.drain;
    if (now - endedAt_ < allowance) return false;
    if (lockstep) {
      forcing_ = true;
      forcedPass();
    }
    applyDue();
    return true;
  }

 private:
  const NodeOptions& options_;
  bool started_{false};
  bool ended_{false};
  bool forcing_{false};
  double endedAt_{0.0};
  double lastHeartbeat_{-1e9};
};

}  // namespace cov::net
