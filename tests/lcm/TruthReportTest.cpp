// The truth report over a lossy bus (docs/ARCHITECTURE.md "The truth report"): cov-sim sends a
// metrics sample again when asked (repair_t METRICS, from its ring of recent samples), and
// team::RunCollector asks for the ticks it lacks, interpolates those that never come and
// counts them, and keeps a bounded window in memory whatever the mission's length.
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <cov/net/Endpoint.h>
#include <cov/net/ProcessNames.h>
#include <cov/team/RunCollector.h>
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "MemqStage.h"

namespace cov {
namespace {

using net::Endpoint;

using test::Inbox;
using test::kMission;
using test::kQueue;
using test::pump;
using test::twoAgents;

repair_t askFor(std::int8_t kind, std::vector<std::int64_t> ticks) {
  repair_t r{};
  r.kind = kind;
  r.agent = -1;
  r.n = static_cast<std::int32_t>(ticks.size());
  r.ticks = std::move(ticks);
  return r;
}

TEST(SimNode, SendsAMetricsSampleAgainWhenAskedWithANewHeader) {
  lcm::LCM lcm("memq://");
  net::NodeOptions o = test::lockstep();
  SimNode sim(lcm, twoAgents(3.0), o);
  Endpoint team(lcm, kMission, net::kCoordinatorName, kQueue);
  Endpoint launch(lcm, kMission, net::kLaunchName, kQueue);
  Inbox<metrics_t> metrics;
  metrics.listen(launch, net::kMetricsChannel);
  team.publishStatus(net::kCoordinatorName, -1, status_t::READY, -1);
  Endpoint agent0(lcm, kMission, net::agentName(0), kQueue);
  Endpoint agent1(lcm, kMission, net::agentName(1), kQueue);
  agent0.publishStatus(net::kAgentProcess, 0, status_t::READY, -1);
  agent1.publishStatus(net::kAgentProcess, 1, status_t::READY, -1);
  pump(lcm);
  sim.poll();  // starts: the metrics of tick 0
  pump(lcm);
  ASSERT_EQ(metrics.got.size(), 1u);
  const metrics_t first = metrics.got[0];
  ASSERT_EQ(first.tick, 0);

  // Tick 0 again, and tick 5, which does not exist yet: one copy of tick 0, stamped anew.
  repair_t r = askFor(repair_t::METRICS, {0, 5});
  launch.publish(net::kRepairChannel, r);
  pump(lcm);
  pump(lcm);
  ASSERT_EQ(metrics.got.size(), 2u);
  const metrics_t& again = metrics.got[1];
  EXPECT_EQ(again.tick, 0);
  EXPECT_EQ(again.rms_error, first.rms_error);
  EXPECT_EQ(again.lambda_median, first.lambda_median);
  EXPECT_EQ(again.path_length, first.path_length);
  EXPECT_EQ(again.seq, first.seq + 1);
  EXPECT_EQ(again.sender, net::kSimName);
  // Another kind of request is not cov-sim's metrics to send.
  r = askFor(repair_t::TICK, {0});
  launch.publish(net::kRepairChannel, r);
  pump(lcm);
  pump(lcm);
  EXPECT_EQ(metrics.got.size(), 2u);
}

/// Plays cov-sim for a RunCollector: metrics_t of tick k with ê = 50 − k, e = 2k, ē = 100 + k,
/// mean K = 10k, k % 3 objectives, Λ's distribution every 10 ticks.
struct FakeSim {
  lcm::LCM lcm{"memq://"};
  Endpoint sim{lcm, kMission, net::kSimName, kQueue};
  Endpoint listener{lcm, kMission, "test", kQueue};
  Inbox<repair_t> requests;
  std::int64_t total;

  explicit FakeSim(std::int64_t totalTicks) : total(totalTicks) {
    requests.listen(listener, net::kRepairChannel);
  }
  void send(std::int64_t k) {
    MetricsSample s;
    s.time = 0.1 * static_cast<double>(k);
    s.rmsError = 50.0 - static_cast<double>(k);
    s.error = 2.0 * static_cast<double>(k);
    s.meanError = 100.0 + static_cast<double>(k);
    s.meanPower = 10.0 * static_cast<double>(k);
    s.objectives = static_cast<int>(k % 3);
    BoxStats b;
    b.median = static_cast<double>(k);
    metrics_t m{};
    net::toMessage(s, k % 10 == 0 ? std::optional<BoxStats>(b) : std::nullopt, m);
    m.tick = k;
    m.total_ticks = total;
    m.n_agents = 2;
    m.path_length = {1.0, static_cast<double>(k)};
    m.present = {1, 1};
    m.power = "variable";
    m.seed = 7;
    sim.publish(net::kMetricsChannel, m);
    pump(lcm);
  }
};

TEST(RunCollector, AsksForTheTicksItLacksAndInterpolatesThoseThatNeverCome) {
  FakeSim bus(30);
  team::RunCollector c(bus.lcm, twoAgents(3.0), kMission, kQueue);
  for (std::int64_t k = 0; k <= 30; ++k)
    if (k != 3 && k != 7 && k != 20 && k != 21) bus.send(k);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.samples(), 27);
  EXPECT_EQ(c.missing(), 4);
  c.poll(100.0);
  pump(bus.lcm);
  ASSERT_EQ(bus.requests.got.size(), 1u);
  const repair_t& r = bus.requests.got[0];
  EXPECT_EQ(r.kind, +repair_t::METRICS);  // + : LCM declares the constants, never defines them
  EXPECT_EQ(r.agent, -1);
  EXPECT_EQ(r.sender, net::kLaunchName);
  EXPECT_EQ(r.ticks, (std::vector<std::int64_t>{3, 7, 20, 21}));
  c.poll(100.05);  // within kRepairEvery: no new request
  pump(bus.lcm);
  EXPECT_EQ(bus.requests.got.size(), 1u);

  // Tick 3 from a sender that is not cov-sim is not taken.
  Endpoint other(bus.lcm, kMission, net::kCoordinatorName, kQueue);
  metrics_t forged{};
  MetricsSample zero;
  net::toMessage(zero, std::nullopt, forged);
  forged.tick = 3;
  forged.total_ticks = 30;
  forged.n_agents = 2;
  forged.path_length = {0.0, 0.0};
  forged.present = {1, 1};
  other.publish(net::kMetricsChannel, forged);
  pump(bus.lcm);
  EXPECT_EQ(c.samples(), 27);
  bus.send(7);  // the answer for tick 7; a second copy is a duplicate
  bus.send(7);
  EXPECT_EQ(c.samples(), 28);
  EXPECT_EQ(c.recovered(), 1);
  c.poll(100.2);
  pump(bus.lcm);
  ASSERT_EQ(bus.requests.got.size(), 2u);
  EXPECT_EQ(bus.requests.got[1].ticks, (std::vector<std::int64_t>{3, 20, 21}));

  c.finish();
  EXPECT_EQ(c.interpolated(), 3);
  const report::RunResult run = c.result(1.5);
  ASSERT_EQ(run.samples.size(), 31u);
  EXPECT_EQ(run.metricsMissing, 3);
  EXPECT_EQ(run.seed, 7u);
  EXPECT_EQ(run.power, "variable");
  EXPECT_EQ(run.pathLengths, (std::vector<double>{1.0, 30.0}));
  EXPECT_EQ(run.wallSeconds, 1.5);
  for (std::int64_t k = 0; k <= 30; ++k) {
    SCOPED_TRACE(k);
    const MetricsSample& s = run.samples[static_cast<std::size_t>(k)];
    // The fields are linear in k: the interpolation between the received neighbours (2 and 4;
    // 19 and 22) gives them exactly (to rounding), the objectives rounded: (2 % 3 + 4 % 3)/2 =
    // 1.5 → 2; 19 % 3 = 22 % 3 = 1, so 1 at 20 and 21.
    EXPECT_NEAR(s.time, 0.1 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(s.rmsError, 50.0 - static_cast<double>(k), 1e-12);
    EXPECT_NEAR(s.error, 2.0 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(s.meanError, 100.0 + static_cast<double>(k), 1e-12);
    EXPECT_NEAR(s.meanPower, 10.0 * static_cast<double>(k), 1e-12);
    const int objectives = k == 3 ? 2 : k == 20 || k == 21 ? 1 : static_cast<int>(k % 3);
    EXPECT_EQ(s.objectives, objectives);
  }
  // The distributions of ticks 0, 10 and 30 arrived; tick 20's was lost with its sample.
  ASSERT_EQ(run.distribution.size(), 3u);
  EXPECT_EQ(run.distribution[1].time, 1.0);
  EXPECT_EQ(run.distribution[1].box.median, 10.0);
  EXPECT_EQ(run.distribution[2].box.median, 30.0);
}

TEST(RunCollector, GivesUpATickOnceTheWindowHasPassedItAndKeepsNoMoreThanTheWindow) {
  const std::int64_t total = 2000;
  FakeSim bus(total);
  team::RunCollector c(bus.lcm, twoAgents(200.0), kMission, kQueue);
  const auto window = static_cast<std::size_t>(team::RunCollector::kWindow);
  for (std::int64_t k = 0; k <= 3 + team::RunCollector::kWindow; ++k) {
    if (k != 3) bus.send(k);
    ASSERT_LE(c.held(), window) << k;
  }
  EXPECT_EQ(c.interpolated(), 0);  // tick 3 is still within the window: it may come
  EXPECT_EQ(c.held(), window);     // ticks 4 .. 3 + kWindow, behind it
  bus.send(4 + team::RunCollector::kWindow);
  EXPECT_EQ(c.interpolated(), 1);  // now it is given up
  EXPECT_EQ(c.held(), 0u);         // and everything behind it gone to the spool
  bus.send(3);                     // too late: not taken
  EXPECT_EQ(c.recovered(), 0);
  // Tick 0 lost as well on a second collector: it holds the next sample's figures, at t = 0.
  FakeSim bus2(30);
  team::RunCollector c2(bus2.lcm, twoAgents(3.0), kMission, kQueue);
  for (std::int64_t k = 2; k <= 30; ++k) bus2.send(k);
  c2.finish();
  const report::RunResult r2 = c2.result(0.0);
  ASSERT_EQ(r2.samples.size(), 31u);
  EXPECT_EQ(r2.metricsMissing, 2);
  EXPECT_EQ(r2.samples[0].time, 0.0);
  EXPECT_NEAR(r2.samples[1].time, 0.1, 1e-12);
  EXPECT_EQ(r2.samples[0].rmsError, 48.0);
  EXPECT_EQ(r2.samples[1].rmsError, 48.0);
}

TEST(RunCollector, KeepsTheHeartbeatsOfTheTeamOnly) {
  FakeSim bus(30);
  team::RunCollector c(bus.lcm, twoAgents(3.0), kMission, kQueue);
  Endpoint agent1(bus.lcm, kMission, net::agentName(1), kQueue);
  Endpoint stranger(bus.lcm, kMission, "cov-agent-99", kQueue);
  agent1.publishStatus(net::kAgentProcess, 1, status_t::RUNNING, 4);
  stranger.publishStatus(net::kAgentProcess, 1, status_t::RUNNING, 4);
  pump(bus.lcm);
  ASSERT_EQ(c.statuses().size(), 1u);
  EXPECT_EQ(c.statuses().begin()->first, net::agentName(1));
}

}  // namespace
}  // namespace cov
