#include <cov/net/Channels.h>
#include <cov/net/ProcessNames.h>
#include <cov/team/RunCollector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cov::team {

// One committed tick in the spool file: the sample and, at the sampling times, Λ's
// distribution. Plain data, written and read back with fwrite/fread by this process alone.
struct RunCollector::Spooled {
  MetricsSample sample;
  BoxStats box;
  int hasBox{0};
};

RunCollector::RunCollector(lcm::LCM& lcm, const Scenario& scenario, const std::string& mission,
                           int queueCapacity, std::shared_ptr<const net::TeamKey> key)
    : endpoint_(lcm, mission, net::kLaunchName, queueCapacity, std::move(key)),
      total_(static_cast<std::int64_t>(scenario.steps())),
      spool_(std::tmpfile(), &std::fclose) {
  if (!spool_) throw std::runtime_error("RunCollector: cannot make a spool file for the metrics");
  const auto domain = scenario.buildDomain();
  const net::MessageLimits limits = net::messageLimits(scenario, *domain);
  endpoint_.subscribe<metrics_t>(net::kMetricsChannel, &RunCollector::onMetrics, this, limits);
  endpoint_.subscribe<status_t>(net::kStatusChannel, &RunCollector::onStatus, this, limits);
  request_.kind = repair_t::METRICS;
  request_.agent = -1;
}

RunCollector::~RunCollector() = default;

void RunCollector::onMetrics(const metrics_t& m) {
  // Validated (net::isValid: cov-sim's, of this mission's length); a tick held is a copy.
  if (m.tick <= committed_ || window_.count(m.tick)) return;
  ++received_;
  if (m.tick < newest_) ++recovered_;
  if (m.tick > newest_) {
    newest_ = m.tick;
    lastRms_ = m.rms_error;
    lastTime_ = m.t;
    seed_ = m.seed;
    power_ = m.power;
    pathLengths_ = m.path_length;
    avoidanceActive_ = m.avoidance_active;  // counts since the start: the newest has them all
    obstacleIncursions_ = m.obstacle_incursions;
    agentSteps_ = m.total_ticks * m.n_agents;
  }
  // The smallest of every sample's (each is cov-sim's minimum so far); -1: a team of one.
  minSeparation_ =
      std::fmin(minSeparation_, m.min_separation < 0.0 ? std::numeric_limits<double>::infinity()
                                                       : m.min_separation);
  if (window_.empty() && m.tick == committed_ + 1) {  // in order, nothing missing: kept as is
    MetricsSample s;
    net::fromMessage(m, s);
    commit(s, net::distributionOf(m));
    return;
  }
  window_.emplace(m.tick, m);
  advance(newest_ - kWindow - 1);  // the window: at most kWindow ticks after a missing one
}

// A team process's heartbeat (net::isValid takes the team's names alone: a flood of names
// cannot grow the map).
void RunCollector::onStatus(const status_t& m) { statuses_[m.sender] = m; }

void RunCollector::commit(const MetricsSample& s, const std::optional<BoxStats>& box) {
  Spooled r;
  r.sample = s;
  r.hasBox = box ? 1 : 0;
  if (box) r.box = *box;
  if (std::fwrite(&r, sizeof r, 1, spool_.get()) != 1)
    throw std::runtime_error("RunCollector: cannot write the metrics spool file");
  lastCommitted_ = s;
  ++committed_;
}

void RunCollector::advance(std::int64_t giveUpTo) {
  for (;;) {
    const std::int64_t next = committed_ + 1;
    auto it = window_.lower_bound(next);
    if (it != window_.end() && it->first == next) {
      MetricsSample s;
      net::fromMessage(it->second, s);
      commit(s, net::distributionOf(it->second));
      window_.erase(it);
      continue;
    }
    if (next > giveUpTo || next > newest_) return;
    // Lost for good: a straight line between the last committed sample and the next
    // received one (the next one held when tick 0 is missing). Cost: one sample per tick.
    MetricsSample after;
    net::fromMessage(it->second, after);  // it: the next received tick, > next
    MetricsSample s = after;
    if (committed_ >= 0) {
      const double w = 1.0 / static_cast<double>(it->first - committed_);
      const MetricsSample& a = lastCommitted_;
      auto lerp = [w](double x, double y) { return x + w * (y - x); };
      s.time = lerp(a.time, after.time);
      s.error = lerp(a.error, after.error);
      s.rmsError = lerp(a.rmsError, after.rmsError);
      s.meanError = lerp(a.meanError, after.meanError);
      s.meanPower = lerp(a.meanPower, after.meanPower);
      s.objectives = static_cast<int>(std::lround(lerp(a.objectives, after.objectives)));
    } else {
      s.time = after.time * static_cast<double>(next) / static_cast<double>(it->first);
    }
    commit(s, std::nullopt);
    ++interpolated_;
  }
}

void RunCollector::poll(double now) {
  if (now - lastRequest_ < kRepairEvery || newest_ - committed_ <= 1) return;
  // The missing ticks between the spool and the newest, oldest first, at most one request's
  // worth: O(kWindow) per call.
  request_.ticks.clear();
  auto it = window_.begin();
  for (std::int64_t k = committed_ + 1;
       k < newest_ && request_.ticks.size() < static_cast<std::size_t>(net::kMaxRepairTicks); ++k) {
    while (it != window_.end() && it->first < k) ++it;
    if (it == window_.end() || it->first != k) request_.ticks.push_back(k);
  }
  if (request_.ticks.empty()) return;
  request_.n = static_cast<std::int32_t>(request_.ticks.size());
  endpoint_.publish(net::kRepairChannel, request_);
  ++requests_;
  lastRequest_ = now;
}

void RunCollector::finish() { advance(newest_); }

report::RunResult RunCollector::result(double wallSeconds) const {
  report::RunResult r;
  r.wallSeconds = wallSeconds;
  r.seed = static_cast<std::uint64_t>(seed_);
  r.power = power_;
  r.pathLengths = pathLengths_;
  r.metricsMissing = interpolated_;
  r.minSeparation = minSeparation_;
  r.avoidanceActiveSteps = avoidanceActive_;
  r.obstacleIncursions = obstacleIncursions_;
  r.agentSteps = agentSteps_;
  std::FILE* f = spool_.get();
  if (std::fflush(f) != 0 || std::fseek(f, 0, SEEK_SET) != 0)
    throw std::runtime_error("RunCollector: cannot read the metrics spool file");
  r.samples.reserve(static_cast<std::size_t>(committed_ + 1));
  Spooled s;
  for (std::int64_t k = 0; k <= committed_; ++k) {
    if (std::fread(&s, sizeof s, 1, f) != 1)
      throw std::runtime_error("RunCollector: the metrics spool file is short");
    r.samples.push_back(s.sample);
    if (s.hasBox) r.distribution.push_back({s.sample.time, s.box});
  }
  std::fseek(f, 0, SEEK_END);  // further commits append
  return r;
}

}  // namespace cov::team
