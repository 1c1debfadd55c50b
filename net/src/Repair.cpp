#include <cov/mission/Team.h>
#include <cov/net/Repair.h>

#include <cstdio>

namespace cov::net {

std::size_t repairWindowSteps(double dt) {
  return std::clamp<std::size_t>(stepsOf(kRepairWindow, dt), 16, kRingMaxSteps);
}

std::string RepairCounters::line() const {
  char buf[192];
  std::snprintf(buf, sizeof buf,
                "requests %lld answers %lld repaired %lld duplicates %lld resends %lld",
                static_cast<long long>(requests), static_cast<long long>(answers),
                static_cast<long long>(repaired), static_cast<long long>(duplicates),
                static_cast<long long>(resends));
  return buf;
}

}  // namespace cov::net
