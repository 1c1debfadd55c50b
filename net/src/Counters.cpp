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
                             std::int64_t seq, Counters& c) {
  const std::string key = channel + '\n' + sender;
  auto it = last_.find(key);
  if (it == last_.end()) {
    last_.emplace(key, seq);
    return;
  }
  if (seq > it->second) {
    c.dropped += seq - it->second - 1;
    it->second = seq;
  } else {
    ++c.reordered;
  }
}

}  // namespace cov::net
