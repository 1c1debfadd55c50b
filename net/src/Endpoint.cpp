#include <cov/net/Channels.h>
#include <cov/net/Endpoint.h>

namespace cov::net {

Endpoint::Endpoint(lcm::LCM& lcm, std::string mission, std::string sender, int queueCapacity,
                   std::shared_ptr<const TeamKey> key)
    : lcm_(lcm),
      mission_(std::move(mission)),
      sender_(std::move(sender)),
      queueCapacity_(queueCapacity),
      key_(std::move(key)),
      boot_(nowUtime()) {}

Endpoint::~Endpoint() {
  for (auto& s : subs_)
    if (s->subscription) lcm_.unsubscribe(s->subscription);
}

void Endpoint::publishStatus(const std::string& process, int agent, std::int8_t state,
                             std::int64_t tick, std::int64_t lastDelta) {
  status_t s;
  s.process = process;
  s.agent = agent;
  s.state = state;
  s.tick = tick;
  s.last_delta = lastDelta;
  s.received = counters_.received;
  s.dropped = counters_.dropped;
  s.rejected = counters_.rejected();
  s.rejected_unsigned = counters_.rejectedUnsigned;
  s.rejected_forged = counters_.rejectedForged;
  s.rejected_replayed = counters_.rejectedReplayed;
  publish(kStatusChannel, s);
}

void Endpoint::requestKeyframe(int agent) {
  repair_t r;
  r.kind = repair_t::KEYFRAME;
  r.agent = agent;
  r.n = 0;
  publish(kRepairChannel, r);
}

}  // namespace cov::net
