#include <cov/net/Channels.h>
#include <cov/net/ProcessNames.h>
#include <cov/team/RunCollector.h>

#include <stdexcept>

namespace cov::team {

RunCollector::RunCollector(lcm::LCM& lcm, const Scenario& scenario, const std::string& mission,
                           int queueCapacity)
    : endpoint_(lcm, mission, net::kLaunchName, queueCapacity),
      total_(static_cast<std::int64_t>(scenario.steps())) {
  const auto domain = scenario.buildDomain();
  const net::MessageLimits limits{scenario.agentCount(), domain->sizeX(), domain->sizeY()};
  endpoint_.subscribe<metrics_t>(net::kMetricsChannel, &RunCollector::onMetrics, this, limits);
  endpoint_.subscribe<status_t>(net::kStatusChannel, &RunCollector::onStatus, this, limits);
}

void RunCollector::onMetrics(const metrics_t& m) {
  if (m.total_ticks != total_) return;
  byTick_[m.tick] = m;
  if (m.tick > lastTick_) {
    lastTick_ = m.tick;
    lastRms_ = m.rms_error;
    lastTime_ = m.t;
  }
}

void RunCollector::onStatus(const status_t& m) { statuses_[m.sender] = m; }

std::int64_t RunCollector::missing() const {
  return (total_ + 1) - static_cast<std::int64_t>(byTick_.size());
}

report::RunResult RunCollector::result(double wallSeconds) const {
  if (missing() != 0)
    throw std::runtime_error("RunCollector::result(): " + std::to_string(missing()) + " of " +
                             std::to_string(total_ + 1) + " metrics samples never arrived");
  return prefix(wallSeconds);
}

report::RunResult RunCollector::prefix(double wallSeconds) const {
  report::RunResult r;
  r.wallSeconds = wallSeconds;
  const metrics_t* last = nullptr;
  std::int64_t expected = 0;
  for (const auto& [tick, m] : byTick_) {
    if (tick != expected++) break;
    last = &m;
    MetricsSample s;
    net::fromMessage(m, s);
    r.samples.push_back(s);
    if (const std::optional<BoxStats> box = net::distributionOf(m))
      r.distribution.push_back({m.t, *box});
  }
  if (last) {
    r.seed = static_cast<std::uint64_t>(last->seed);
    r.power = last->power;
    r.pathLengths = last->path_length;
  }
  return r;
}

}  // namespace cov::team
