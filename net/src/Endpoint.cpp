#include <cov/net/Endpoint.h>

namespace cov::net {

Endpoint::Endpoint(lcm::LCM& lcm, std::string mission, std::string sender, int queueCapacity)
    : lcm_(lcm),
      mission_(std::move(mission)),
      sender_(std::move(sender)),
      queueCapacity_(queueCapacity) {}

Endpoint::~Endpoint() {
  for (auto& s : subs_)
    if (s->subscription) lcm_.unsubscribe(s->subscription);
}

}  // namespace cov::net
