#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace cov::net {

/// What one process counted on the bus: the figures every process prints on exit.
struct Counters {
  std::int64_t received{0};          //!< messages accepted (decoded, valid, this mission)
  std::int64_t dropped{0};           //!< sequence gaps, summed over the sender streams
  std::int64_t reordered{0};         //!< a sequence number at or below the last seen (late/dup)
  std::int64_t rejectedDecode{0};    //!< undecodable bytes (bad fingerprint, short, bad count)
  std::int64_t rejectedInvalid{0};   //!< decoded, but a field out of range
  std::int64_t rejectedMission{0};   //!< another mission's message
  std::int64_t rejectedUnsigned{0};  //!< with a key: a message without a seal
  std::int64_t rejectedForged{0};    //!< with a key: a seal that does not verify
  std::int64_t rejectedReplayed{0};  //!< with a key: seen already, too old, or an older boot
  std::int64_t publishFailures{0};   //!< lcm publish returned an error

  std::int64_t rejected() const {
    return rejectedDecode + rejectedInvalid + rejectedMission + rejectedUnsigned + rejectedForged +
           rejectedReplayed;
  }
  /// Adds every counter of `o`; each sum stops at the largest int64 (a forged sequence
  /// number makes `dropped` that large).
  Counters& operator+=(const Counters& o);
  /// "received 10 dropped 0 rejected 2 (decode 1 invalid 0 mission 1 unsigned 0 forged 0
  /// replayed 0) reordered 0 publish_failures 0"
  std::string line() const;
};

/// Per-stream sequence tracking: a stream is (channel, sender), the messages of one
/// incarnation of the sender (its `boot`). The first message of a stream sets its base (a
/// process that starts late has lost nothing); a larger boot is the sender started again, a
/// new stream from its first message. Behind the highest seq a stream remembers which of the
/// last kReplayWindow numbers it has seen, so that a copy can be told from a late arrival.
/// docs/ARCHITECTURE.md "Messages" and "Authentication".
class SequenceTracker {
 public:
  /// Sequence numbers remembered behind a stream's highest.
  static constexpr std::int64_t kReplayWindow = 64;

  enum class Seen {
    kNew,        //!< the first of its stream (or of a new boot), or past the highest
    kLate,       //!< behind the highest, inside the window, not seen before
    kDuplicate,  //!< seen before
    kTooOld,     //!< behind the window: cannot be told from a copy
    kOldBoot,    //!< of an older incarnation than the stream's
  };
  /// Records (boot, seq) on the stream; adds a gap to `c.dropped`. Allocates only for a
  /// stream's first message (the caller refuses names outside the team before).
  Seen record(const std::string& channel, const std::string& sender, std::int64_t boot,
              std::int64_t seq, Counters& c);
  /// Streams held: one per (channel, sender) ever seen.
  std::size_t streams() const { return streams_.size(); }

 private:
  struct Stream {
    std::int64_t boot{0};
    std::int64_t last{0};   // the highest seq seen of this boot
    std::uint64_t seen{1};  // bit i: last − i was seen
  };
  std::map<std::string, Stream, std::less<>> streams_;
  std::string key_;  // reused: building a stream's key allocates only while it grows
};

}  // namespace cov::net
