#pragma once

#include <cov/net/Clock.h>
#include <cov/net/Counters.h>
#include <cov/net/Messages.h>
#include <cov/net/TeamKey.h>

#include <exception>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cov::net {

/// One process's side of the bus, the LCM boundary in one place: it stamps what it publishes
/// (utime, mission, sender, a sequence number per channel) and it decodes what it receives
/// with validation, so that a malformed message or another mission's is counted and never
/// reaches a handler, and never crashes the process. With the team's key it seals what it
/// publishes and takes only sealed messages it has not seen (docs/ARCHITECTURE.md
/// "Authentication").
class Endpoint {
 public:
  /// A boot this far past the receiver's clock is refused with a key [µs]: the team's clocks
  /// agree better than that (docs/ARCHITECTURE.md "Authentication").
  static constexpr std::int64_t kBootAhead = 60'000'000;

  /// @param queueCapacity messages each subscription holds (LCM's default, 30, drops bursts)
  /// @param key the team's key, or none (nothing sealed, nothing checked)
  Endpoint(lcm::LCM& lcm, std::string mission, std::string sender, int queueCapacity,
           std::shared_ptr<const TeamKey> key = nullptr);
  ~Endpoint();
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  const std::string& mission() const { return mission_; }
  const std::string& sender() const { return sender_; }
  lcm::LCM& lcm() { return lcm_; }
  const Counters& counters() const { return counters_; }
  /// Sender streams held (SequenceTracker): bounded by the team's names.
  std::size_t streams() const { return tracker_.streams(); }

  /// The heartbeat every process sends: who it is, its state and tick, and its counters;
  /// an agent's last delta step (status_t.last_delta).
  void publishStatus(const std::string& process, int agent, std::int8_t state, std::int64_t tick,
                     std::int64_t lastDelta = -1);
  /// Asks for a keyframe now (repair_t KEYFRAME): of agent `agent`'s replica, or of the
  /// coordinator's map with -1 (docs/ARCHITECTURE.md "Restarts").
  void requestKeyframe(int agent);

  /// This incarnation of the process: µs since the Unix epoch when the Endpoint was made.
  std::int64_t boot() const { return boot_; }

  /// Fills the header fields of `msg`: now, the mission, the sender, the channel's next seq,
  /// the boot.
  template <class Msg>
  void stamp(const char* channel, Msg& msg) {
    msg.utime = nowUtime();
    msg.mission = mission_;
    msg.sender = sender_;
    msg.seq = nextSeq_[channel]++;
    msg.boot = boot_;
  }
  /// Publishes `msg` as it is (stamped by stamp()), sealed with the key when there is one; a
  /// failure is counted. The buffer is reused: no allocation once it has grown.
  template <class Msg>
  void send(const char* channel, const Msg& msg) {
    const int size = msg.getEncodedSize();
    sendBuf_.resize(static_cast<std::size_t>(size) + (key_ ? kSealBytes : 0));
    if (msg.encode(sendBuf_.data(), 0, size) != size) {
      ++counters_.publishFailures;
      return;
    }
    if (key_) key_->seal(channel, sendBuf_.data(), static_cast<std::size_t>(size));
    if (lcm_.publish(channel, sendBuf_.data(), static_cast<unsigned>(sendBuf_.size())) != 0)
      ++counters_.publishFailures;
  }
  /// stamp(), then send(): what every message but one with stamped parts needs.
  template <class Msg>
  void publish(const char* channel, Msg& msg) {
    stamp(channel, msg);
    send(channel, msg);
  }

  /// Calls (obj->*handler)(msg) for every message on `channel` that decodes, belongs to this
  /// mission and passes `valid` (when given). Everything else is counted, never thrown.
  template <class Msg, class Obj>
  void subscribe(const char* channel, void (Obj::*handler)(const Msg&), Obj* obj,
                 std::function<bool(const Msg&)> valid = {}) {
    auto sub = std::make_unique<Typed<Msg, Obj>>();
    sub->endpoint = this;
    sub->obj = obj;
    sub->handler = handler;
    sub->valid = std::move(valid);
    sub->subscription = lcm_.subscribe(channel, &Typed<Msg, Obj>::onRaw, sub.get());
    if (sub->subscription) sub->subscription->setQueueCapacity(queueCapacity_);
    subs_.push_back(std::move(sub));
  }
  /// The same with the receivers' checks of net/Messages: isValid(msg, limits).
  template <class Msg, class Obj>
  void subscribe(const char* channel, void (Obj::*handler)(const Msg&), Obj* obj,
                 const MessageLimits& limits) {
    subscribe<Msg, Obj>(channel, handler, obj,
                        [limits](const Msg& m) { return isValid(m, limits); });
  }

 private:
  struct Subscription {
    virtual ~Subscription() = default;
    lcm::Subscription* subscription{nullptr};
  };
  template <class Msg, class Obj>
  struct Typed final : Subscription {
    Endpoint* endpoint{nullptr};
    Obj* obj{nullptr};
    void (Obj::*handler)(const Msg&){nullptr};
    std::function<bool(const Msg&)> valid;
    Msg msg;  // reused: decoding keeps the vectors' capacity

    void onRaw(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      Counters& c = endpoint->counters_;
      const TeamKey* key = endpoint->key_.get();
      int size = static_cast<int>(rbuf->data_size);
      if (key) {  // the seal first: nothing unsealed reaches the decoder
        const auto* bytes = static_cast<const std::uint8_t*>(rbuf->data);
        const TeamKey::Check k = key->check(channel, bytes, rbuf->data_size);
        if (k != TeamKey::Check::kSigned) {
          ++(k == TeamKey::Check::kUnsigned ? c.rejectedUnsigned : c.rejectedForged);
          return;
        }
        size -= static_cast<int>(kSealBytes);
      }
      int used = -1;
      // docs/PLATFORM.md: decode returns -1 on a bad fingerprint or short buffer, throws
      // std::length_error on a negative count and may throw std::bad_alloc on a huge one.
      try {
        if (arraysFit(static_cast<const Msg*>(nullptr), rbuf->data, size))
          used = msg.decode(rbuf->data, 0, size);
      } catch (const std::exception&) {
        used = -1;
      }
      if (used < 0 || (key && used != size)) {  // sealed: nothing between encoding and seal
        ++c.rejectedDecode;
        msg = Msg();  // drop whatever a failed decode allocated
        return;
      }
      fitArrays(msg);
      if (msg.mission != endpoint->mission_) {
        ++c.rejectedMission;
        return;
      }
      if (msg.sender.empty() || msg.seq < 0 || (valid && !valid(msg)) ||
          (key && msg.boot > nowUtime() + kBootAhead)) {
        ++c.rejectedInvalid;
        return;
      }
      const SequenceTracker::Seen seen =
          endpoint->tracker_.record(channel, msg.sender, msg.boot, msg.seq, c);
      if (seen != SequenceTracker::Seen::kNew) {
        // With a key only a late arrival is new: a copy, one behind the window or one of an
        // older incarnation is a replay. Without, it is handled and counted reordered.
        if (key && seen != SequenceTracker::Seen::kLate) {
          ++c.rejectedReplayed;
          return;
        }
        ++c.reordered;
      }
      ++c.received;
      (obj->*handler)(msg);
    }
  };

  lcm::LCM& lcm_;
  std::string mission_;
  std::string sender_;
  int queueCapacity_;
  std::shared_ptr<const TeamKey> key_;
  std::int64_t boot_;
  Counters counters_;
  SequenceTracker tracker_;
  std::map<std::string, std::int64_t> nextSeq_;
  std::vector<std::uint8_t> sendBuf_;
  std::vector<std::unique_ptr<Subscription>> subs_;
};

}  // namespace cov::net
