#pragma once

#include <cov/net/Endpoint.h>
#include <cov/net/Messages.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cov::team {

/// Listens to cov-sim's true metrics (metrics_t) and the team's heartbeats, and turns them
/// into the report::RunResult that cov-run would have made in-process.
class RunCollector {
 public:
  RunCollector(lcm::LCM& lcm, const Scenario& scenario, const std::string& mission,
               int queueCapacity);

  /// The last sample has arrived.
  bool finished() const { return lastTick_ >= total_; }
  std::int64_t samples() const { return static_cast<std::int64_t>(byTick_.size()); }
  std::int64_t total() const { return total_; }
  double lastRmsError() const { return lastRms_; }
  double lastTime() const { return lastTime_; }
  /// Sample ticks in 0..total that never arrived.
  std::int64_t missing() const;
  /// Every sample from 0 to total, in tick order. @throw std::runtime_error when one is missing.
  report::RunResult result(double wallSeconds) const;
  /// The samples from tick 0 up to the first one that never arrived (a log cut short, a
  /// mission stopped early): what result() returns when nothing is missing.
  report::RunResult prefix(double wallSeconds) const;

  const net::Endpoint& endpoint() const { return endpoint_; }
  /// The last heartbeat of each process by name (state, counters).
  const std::map<std::string, status_t>& statuses() const { return statuses_; }

 private:
  void onMetrics(const metrics_t& m);
  void onStatus(const status_t& m);

  net::Endpoint endpoint_;
  std::int64_t total_;
  std::map<std::int64_t, metrics_t> byTick_;
  std::int64_t lastTick_{-1};
  double lastRms_{0.0};
  double lastTime_{0.0};
  std::map<std::string, status_t> statuses_;
};

}  // namespace cov::team
