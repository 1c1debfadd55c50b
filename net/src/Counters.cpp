#include <cov/net/Counters.h>

#include <limits>
#include <sstream>

namespace cov::net {

namespace {
// Counts are non-negative: a sum past the largest int64 stops there.
void addSaturating(std::int64_t& into, std::int64_t c) {
  into = c > std::numeric_limits<std::int64_t>::max() - into
             ? std::numeric_limits<std::int64_t>::max()
             : into + c;
}
}  // namespace

Counters& Counters::operator+=(const Counters& o) {
  for (auto field :
       {&Counters::received, &Counters::dropped, &Counters::reordered, &Counters::rejectedDecode,
        &Counters::rejectedInvalid, &Counters::rejectedMission, &Counters::rejectedUnsigned,
        &Counters::rejectedForged, &Counters::rejectedReplayed, &Counters::publishFailures})
    addSaturating(this->*field, o.*field);
  return *this;
}

std::string Counters::line() const {
  std::ostringstream os;
  os << "received " << received << " dropped " << dropped << " rejected " << rejected()
     << " (decode " << rejectedDecode << " invalid " << rejectedInvalid << " mission "
     << rejectedMission << " unsigned " << rejectedUnsigned << " forged " << rejectedForged
     << " replayed " << rejectedReplayed << ") reordered " << reordered << " publish_failures "
     << publishFailures;
  return os.str();
}

SequenceTracker::Seen SequenceTracker::record(const std::string& channel, const std::string& sender,
                                              std::int64_t boot, std::int64_t seq, Counters& c) {
  key_.assign(channel);
  key_ += '\n';
  key_ += sender;
  auto it = streams_.find(key_);
  if (it == streams_.end()) {
    streams_.emplace(key_, Stream{boot, seq, 1});
    return Seen::kNew;
  }
  Stream& s = it->second;
  if (boot > s.boot) {  // the sender started again: a new stream, nothing lost
    s = Stream{boot, seq, 1};
    return Seen::kNew;
  }
  if (boot < s.boot) return Seen::kOldBoot;
  if (seq > s.last) {
    // A forged seq near 2^63 makes a gap as large: the count stops at the largest int64.
    const std::int64_t gap = seq - s.last - 1;
    addSaturating(c.dropped, gap);
    s.seen = gap + 1 < kReplayWindow ? (s.seen << (gap + 1)) | 1u : 1u;
    s.last = seq;
    return Seen::kNew;
  }
  const std::int64_t behind = s.last - seq;
  if (behind >= kReplayWindow) return Seen::kTooOld;
  const std::uint64_t bit = std::uint64_t{1} << behind;
  if (s.seen & bit) return Seen::kDuplicate;
  s.seen |= bit;
  return Seen::kLate;
}

}  // namespace cov::net
