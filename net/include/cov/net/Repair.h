// Loss repair (docs/ARCHITECTURE.md "Repair"): the rings of recent messages a holder answers
// repair_t requests from, the timers of the requests, and the counters every node prints.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cov::net {

/// A receiver asks for what it misses this long after it found it missing [s] (a message
/// sent just before may still be in flight), then again 2, 4, 8 ... times that later, at most
/// kRepairRetryMax apart, until the deadline.
inline constexpr double kRepairGrace = 3e-4;
inline constexpr double kRepairRetryMax = 0.05;
/// A holder does not send the same message again within this of the last time it went out [s]:
/// one multicast answer serves every requester of one loss (they ask within a moment).
inline constexpr double kAnswerHoldoff = 0.5 * kRepairGrace;
/// A request for the same thing this long after the first one [s] (a requester's first retry
/// is 2·kRepairGrace after it) says the owner's answer did not come: the coordinator then
/// answers too.
inline constexpr double kRepeatedRequest = 1.5 * kRepairGrace;
/// The coordinator also answers at once for an owner it has not heard for this long [s].
inline constexpr double kOwnerSilent = 1.0;
/// How far back the rings reach [time units], at most kRingMaxSteps steps: in lockstep a
/// repair needs the last step or two; in realtime a loss is found at the sender's next delta
/// or heartbeat (0.5 s, 12.5 time units at rtf 25). Beyond it the keyframe repairs.
inline constexpr double kRepairWindow = 20.0;
inline constexpr std::size_t kRingMaxSteps = 512;
/// Steps kept per stream: kRepairWindow / dt, within [16, kRingMaxSteps].
std::size_t repairWindowSteps(double dt);

/// A retry timer: due first `first` seconds after start, then every 2·first, 4·first, ...,
/// at most kRepairRetryMax apart.
class Backoff {
 public:
  void start(double now, double first) {
    active_ = true;
    next_ = now + first;
    interval_ = 2.0 * first;
  }
  void stop() { active_ = false; }
  bool active() const { return active_; }
  /// Seconds until due (0 when due; a large number when stopped).
  double waitFor(double now) const { return active_ ? std::max(0.0, next_ - now) : 1e9; }
  /// Whether it is due at `now`; if so the next one is scheduled.
  bool due(double now) {
    if (!active_ || now < next_) return false;
    next_ = now + interval_;
    interval_ = std::min(2.0 * interval_, kRepairRetryMax);
    return true;
  }

 private:
  bool active_{false};
  double next_{0.0};
  double interval_{0.0};
};

/// The last `steps` messages of each of `streams` streams (a stream: an agent's deltas, or
/// cov-sim's ticks), slot tick % steps. Preallocated: put() assigns into the slot's message,
/// whose arrays keep their capacity, so a warm ring allocates nothing.
template <class Msg>
class MessageRing {
 public:
  struct Slot {
    std::int64_t tick{-1};  //!< the step held, -1: none
    Msg msg;
    double sentAt{-1e9};   //!< [s, steady] when it last went out (or a copy was heard)
    double askedAt{-1e9};  //!< [s, steady] the first request for it
  };

  MessageRing(int streams, std::size_t steps)
      : steps_(steps), slots_(static_cast<std::size_t>(std::max(streams, 1)) * steps) {}

  std::size_t steps() const { return steps_; }
  /// The slot holding `tick` of `stream`, or nullptr.
  Slot* find(int stream, std::int64_t tick) {
    if (stream < 0 || tick < 0 || static_cast<std::size_t>(stream) * steps_ >= slots_.size())
      return nullptr;
    Slot& s = slot(stream, tick);
    return s.tick == tick ? &s : nullptr;
  }
  /// Keeps a copy of `m` as `tick` of `stream` (the slot's older message is forgotten).
  Slot& put(int stream, std::int64_t tick, const Msg& m, double now) {
    Slot& s = slot(stream, tick);
    s.tick = tick;
    s.msg = m;
    s.sentAt = now;
    s.askedAt = -1e9;
    return s;
  }

 private:
  Slot& slot(int stream, std::int64_t tick) {
    return slots_[static_cast<std::size_t>(stream) * steps_ +
                  static_cast<std::size_t>(tick) % steps_];
  }
  std::size_t steps_;
  std::vector<Slot> slots_;
};

/// Whether a holder answers now: not within kAnswerHoldoff of the last time the message went
/// out (marks it sent when it does).
template <class Slot>
bool answerNow(Slot& s, double now) {
  if (now - s.sentAt < kAnswerHoldoff) return false;
  s.sentAt = now;
  return true;
}

/// What a node counted of the repair; every node prints them on exit.
struct RepairCounters {
  std::int64_t requests{0};    //!< repair_t sent
  std::int64_t answers{0};     //!< messages sent again on a request or a repeated tick
  std::int64_t repaired{0};    //!< missing messages that came after they were asked for
  std::int64_t duplicates{0};  //!< copies of a message already held, ignored
  std::int64_t resends{0};     //!< cov-sim: the current tick sent again for want of an answer
  /// "requests 3 answers 1 repaired 3 duplicates 7 resends 0"
  std::string line() const;
};

}  // namespace cov::net
