#include <cov/net/Counters.h>

#include <limits>
#include <sstream>

namespace cov::net {

std::string Counters::line() const {
  std::ostringstream os;
  os << "received " << received << " dropped " << dropped << " rejected " << rejected()
     << " (decode " << rejectedDecode << " invalid " << rejectedInvalid << " mission "
     << rejectedMission << ") reordered " << reordered << " publish_failures " << publishFailures;
  return os.str();
}

void SequenceTracker::record(const std::string& channel, const std::string& sender,
                             std::int64_t boot, std::int64_t seq, Counters& c) {
  key_.assign(channel);
  key_ += '\n';
  key_ += sender;
  auto it = streams_.find(key_);
  if (it == streams_.end()) {
    streams_.emplace(key_, Stream{boot, seq});
    return;
  }
  Stream& s = it->second;
  if (boot > s.boot) {  // the sender started again: a new stream, nothing lost
    s = Stream{boot, seq};
    return;
  }
  if (boot == s.boot && seq > s.last) {
    // A forged seq near 2^63 makes a gap as large: the count stops at the largest int64.
    const std::int64_t gap = seq - s.last - 1;
    c.dropped = gap > std::numeric_limits<std::int64_t>::max() - c.dropped
                    ? std::numeric_limits<std::int64_t>::max()
                    : c.dropped + gap;
    s.last = seq;
  } else {
    ++c.reordered;  // late, a duplicate, or a message of the sender's previous incarnation
  }
}

}  // namespace cov::net
