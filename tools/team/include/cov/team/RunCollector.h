#pragma once

#include <cov/net/Endpoint.h>
#include <cov/net/Messages.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cov::team {

/// Listens to cov-sim's true metrics (metrics_t) and the team's heartbeats, and turns them
/// into the report::RunResult that cov-run would have made in-process.
///
/// Memory is bounded whatever the mission's length (docs/ARCHITECTURE.md "The truth report"):
/// samples are taken in tick order through a window of at most kWindow ticks, and each one
/// that leaves the window is streamed to a spool file on disk; result() reads them back at
/// the end. A tick that never arrives is asked for again (poll(): repair_t METRICS to
/// cov-sim), and once the window has passed it (or at finish()) it is interpolated between
/// its neighbours and counted (interpolated()).
class RunCollector {
 public:
  /// Ticks held in order before a missing one is given up (interpolated): 2 s at rtf 25 with
  /// dt = 0.1, within cov-sim's ring of recent metrics (SimNode::kMetricsRing).
  static constexpr std::int64_t kWindow = 512;
  /// Wall seconds between two repair requests for the ticks still missing.
  static constexpr double kRepairEvery = 0.1;

  /// @param key the team's key (messages sealed and checked), or none
  /// @throw std::runtime_error when the spool file cannot be made
  RunCollector(lcm::LCM& lcm, const Scenario& scenario, const std::string& mission,
               int queueCapacity, std::shared_ptr<const net::TeamKey> key = nullptr);
  ~RunCollector();
  RunCollector(const RunCollector&) = delete;
  RunCollector& operator=(const RunCollector&) = delete;

  /// The last sample has arrived.
  bool finished() const { return newest_ >= total_; }
  /// Distinct samples received.
  std::int64_t samples() const { return received_; }
  std::int64_t total() const { return total_; }
  double lastRmsError() const { return lastRms_; }
  double lastTime() const { return lastTime_; }
  /// Sample ticks in 0..total that never arrived (so far).
  std::int64_t missing() const { return (total_ + 1) - received_; }
  /// Ticks given up and interpolated (within 0..the newest tick received).
  std::int64_t interpolated() const { return interpolated_; }
  /// Samples that arrived after a later one: late, or sent again on request.
  std::int64_t recovered() const { return recovered_; }
  /// repair_t requests published.
  std::int64_t repairRequests() const { return requests_; }
  /// Samples held in memory, waiting for a missing tick before them (at most kWindow).
  std::size_t held() const { return window_.size(); }

  /// Asks cov-sim again for the ticks missing below the newest received, every kRepairEvery
  /// wall seconds (cov-launch calls it; cov-analyze, reading a log, does not).
  void poll(double now);
  /// No more samples will come: the ticks still missing below the newest are interpolated.
  void finish();
  /// The samples from tick 0 to the newest received, in tick order, gaps interpolated
  /// (finish() first); `metricsMissing` is interpolated(). Reads the spool: O(ticks) memory,
  /// once, at the end. @throw std::runtime_error when the spool cannot be read
  report::RunResult result(double wallSeconds) const;

  const net::Endpoint& endpoint() const { return endpoint_; }
  /// The last heartbeat of each process of the team by name (state, counters).
  const std::map<std::string, status_t>& statuses() const { return statuses_; }

 private:
  struct Spooled;
  void onMetrics(const metrics_t& m);
  void onStatus(const status_t& m);
  // Commits every tick after committed_ that is in the window, and gives up (interpolates)
  // the missing ones up to `giveUpTo`.
  void advance(std::int64_t giveUpTo);
  void commit(const MetricsSample& s, const std::optional<BoxStats>& box);

  net::Endpoint endpoint_;
  std::int64_t total_;
  std::map<std::int64_t, metrics_t> window_;  // received, not yet committed (≤ kWindow)
  std::int64_t committed_{-1};                // the last tick in the spool
  std::int64_t newest_{-1};                   // the newest tick received
  std::int64_t received_{0}, interpolated_{0}, recovered_{0}, requests_{0};
  MetricsSample lastCommitted_;
  double lastRms_{0.0};
  double lastTime_{0.0};
  double lastRequest_{-1e9};
  // The newest sample's run-wide figures (result()).
  std::int64_t seed_{0};
  std::string power_;
  std::vector<double> pathLengths_;
  double minSeparation_{std::numeric_limits<double>::quiet_NaN()};  // NaN: no sample yet
  std::int64_t avoidanceActive_{0}, obstacleIncursions_{0}, agentSteps_{0};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> spool_;
  std::map<std::string, status_t> statuses_;
  repair_t request_;
};

}  // namespace cov::team
