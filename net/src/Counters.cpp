#include <cov/net/Counters.h>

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
    c.dropped += seq - s.last - 1;
    s.last = seq;
  } else {
    ++c.reordered;  // late, a duplicate, or a message of the sender's previous incarnation
  }
}

}  // namespace cov::net
