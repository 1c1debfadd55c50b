// Forged messages against the real nodes on memq://, each a case measured on a team without
// a key: what one message with numbers outside the receiver's own mission did (a replica
// spinning, the mission ended, agents parked, a robot's commands overridden, a summary
// replaced), and what it must do: be dropped and counted, never adopted
// (docs/ARCHITECTURE.md "Messages").
#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <cov/net/Endpoint.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/TickWindow.h>
#include <cov/team/RunCollector.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "MemqStage.h"

namespace cov {
namespace {

using net::Endpoint;

using test::Inbox;
using test::kMission;
using test::kQueue;
using test::Stage;

/// Two agents of radius 2 at (5, 5) and (15, 5) on 20 × 10 unit cells, dt = 0.1, objectives
/// every 10 steps, `steps` steps (test::twoAgents).
Scenario pair(int steps) { return test::twoAgents(0.1 * steps); }

/// Tick k of a 200-step mission of pair(): both agents at their starts, present.
tick_t tickAt(std::int64_t k, std::vector<int> contributors = {}, std::int64_t total = 200) {
  return test::tickOf(k, {Vec2(5, 5), Vec2(15, 5)}, std::move(contributors), total);
}

/// Objectives of tick k sending agent 0 to (12, 5) under objective `id`.
objectives_t objectivesAt(std::int64_t k, int id) {
  std::vector<ObjectiveAssignment> a(2);
  a[0].point = Vec2(12, 5);
  a[0].objectiveId = id;
  objectives_t o{};
  net::toMessage(a, {}, k, static_cast<double>(k) * 0.1, o);
  return o;
}

status_t statusOf(const char* process, int agent, std::int8_t state, std::int64_t tick) {
  status_t s{};
  s.last_delta = -1;
  s.process = process;
  s.agent = agent;
  s.state = state;
  s.tick = tick;
  return s;
}

// One forged tick_t at 2^62 made agents and coordinator spin (2^62 decays); one at the last
// tick, or one status "cov-sim DONE", ended the team's mission mid-way.
TEST(Forged, ATickOrAnEndOutsideTheReplicasOwnMissionNeitherSpinsNorEndsIt) {
  const Scenario sc = pair(200);
  Stage bus;
  AgentNode agent(bus.lcm, sc, test::lockstep(0));
  Inbox<command_t> commands;
  commands.listen(bus.listener, net::kCommandChannel);
  tick_t t0 = tickAt(0);
  bus.sim.publish(net::kTickChannel, t0);
  objectives_t o = objectivesAt(0, 4);
  bus.coordinator.publish(net::kObjectivesChannel, o);
  bus.settle(agent);
  ASSERT_EQ(commands.got.size(), 1u);

  tick_t huge = tickAt(std::int64_t{1} << 62);
  bus.sim.publish(net::kTickChannel, huge);
  tick_t last = tickAt(200);  // inside the mission, 200 ticks past the agent's 0
  bus.sim.publish(net::kTickChannel, last);
  status_t done = statusOf(net::kSimName, -1, status_t::DONE, 200);
  bus.sim.publish(net::kStatusChannel, done);  // cov-sim's name, mid-mission
  status_t posing = statusOf(net::kSimName, -1, status_t::DONE, 200);
  bus.agent1.publish(net::kStatusChannel, posing);  // an agent saying it is cov-sim
  bus.settle(agent);
  EXPECT_FALSE(agent.done());
  EXPECT_EQ(agent.map().time(), 0.0);
  // 2 ticks and the impostor refused; the DONE is cov-sim's, taken and set aside.
  EXPECT_EQ(agent.endpoint().counters().rejectedInvalid, 3);

  // The mission goes on: tick 1 (agent 0's own deposit of step 0 in it) is decided.
  tick_t t1 = tickAt(1, {0});
  bus.sim.publish(net::kTickChannel, t1);
  bus.settle(agent);
  ASSERT_EQ(commands.got.size(), 2u);
  EXPECT_EQ(commands.got[1].tick, 1);
  EXPECT_EQ(agent.map().time(), 0.1);

  // A user's stop, from cov-sim, ends it: tick 2 is not decided any more.
  status_t stopped = statusOf(net::kSimName, -1, status_t::STOPPED, 1);
  bus.sim.publish(net::kStatusChannel, stopped);
  tick_t t2 = tickAt(2, {0});
  bus.sim.publish(net::kTickChannel, t2);
  bus.settle(agent);
  EXPECT_EQ(commands.got.size(), 2u);
}

// The same for the coordinator, which has no decision of its own: its map stays at the tick
// it is at, and it goes on with the next.
TEST(Forged, ACoordinatorTakesNoTickBeyondItsWindow) {
  constexpr std::int64_t kSteps = 200000;
  const Scenario sc = pair(kSteps);
  Stage bus;
  CoordinatorNode coordinator(bus.lcm, sc, test::lockstep());
  for (std::int64_t k = 0; k <= 3; ++k) {
    tick_t t = tickAt(k, {}, kSteps);
    bus.sim.publish(net::kTickChannel, t);
    bus.settle(coordinator);
  }
  // Beyond the window by 10^5 ticks: the window grows with the wall time since tick 3 at twice
  // the lockstep pace (TickWindow), which would take 5 s to admit it.
  tick_t far = tickAt(3 + net::kTicksAhead + 100000, {}, kSteps);
  bus.sim.publish(net::kTickChannel, far);
  tick_t edge = tickAt(3 + net::kTicksAhead, {}, kSteps);  // inside the window: a tick after a loss
  Inbox<repair_t> requests;
  requests.listen(bus.listener, net::kRepairChannel);
  bus.sim.publish(net::kTickChannel, edge);
  bus.settle(coordinator);
  EXPECT_EQ(coordinator.endpoint().counters().rejectedInvalid, 1);
  // Taken: the coordinator asks for the ticks it missed before it (docs/ARCHITECTURE.md
  // "Repair"), and moves to it once they come.
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  bus.settle(coordinator);
  ASSERT_FALSE(requests.got.empty());
  EXPECT_EQ(requests.got[0].kind, static_cast<std::int8_t>(repair_t::TICK));
  ASSERT_EQ(requests.got[0].n, net::kTicksAhead - 1);
  EXPECT_EQ(requests.got[0].ticks.front(), 4);
  EXPECT_EQ(requests.got[0].ticks.back(), 2 + net::kTicksAhead);
  for (std::int64_t k = 4; k < 3 + net::kTicksAhead; ++k) {
    tick_t t = tickAt(k, {}, kSteps);
    bus.sim.publish(net::kTickChannel, t);
  }
  bus.settle(coordinator);
  EXPECT_EQ(coordinator.map().time(), static_cast<double>(3 + net::kTicksAhead) * 0.1);
  EXPECT_FALSE(coordinator.done());
}

// A forged keyframe tile with keyframe 10^6 and t = 1.1·10^11: an agent "synced from keyframe
// 1000000 at t = 109951162777.6".
TEST(Forged, AKeyframeOutsideTheMissionIsNotSyncedFrom) {
  const Scenario sc = pair(200);
  Stage bus;
  AgentNode agent(bus.lcm, sc, test::lockstep(0));
  tick_t t50 = tickAt(50);  // a late start: waits for a keyframe
  bus.sim.publish(net::kTickChannel, t50);
  bus.settle(agent);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // past its 20 ms guard
  map_tile_t tile{};
  tile.keyframe = 50 * 256;  // keyframeNumber(50, 0)
  tile.tick = 50;
  tile.t = 5.0;
  tile.tile_index = 0;
  tile.tile_count = 1;
  tile.width = 20;
  tile.height = 10;
  tile.n = 200;
  tile.values.assign(200, 7.0);
  tile.n_agents = 2;
  tile.applied_tick = {49, 49};
  tile.poses = t50.poses;
  map_tile_t forged = tile;
  forged.keyframe = 1000000;
  bus.coordinator.publish(net::kMapTileChannel, forged);
  forged = tile;
  forged.t = 109951162777.6;
  bus.coordinator.publish(net::kMapTileChannel, forged);
  forged = tile;  // a keyframe of the last tick, 150 past the agent's position
  forged.tick = 200;
  forged.t = 20.0;
  forged.applied_tick = {199, 199};
  bus.coordinator.publish(net::kMapTileChannel, forged);
  bus.settle(agent);
  EXPECT_EQ(agent.endpoint().counters().rejectedInvalid, 3);
  EXPECT_EQ(agent.map().value(3, 3), 0.0);  // not synced

  bus.coordinator.publish(net::kMapTileChannel, tile);
  bus.settle(agent);
  EXPECT_EQ(agent.map().time(), 5.0);
  EXPECT_EQ(agent.map().value(3, 3), 7.0);
}

// Forged objectives of a future tick parked the agents: every real update after them was
// "older" and ignored.
TEST(Forged, ObjectivesOfAFutureTickDoNotParkAnAgent) {
  const Scenario sc = pair(200);
  Stage bus;
  AgentNode agent(bus.lcm, sc, test::lockstep(0));
  Inbox<command_t> commands;
  commands.listen(bus.listener, net::kCommandChannel);
  tick_t t0 = tickAt(0);
  bus.sim.publish(net::kTickChannel, t0);
  bus.settle(agent);
  objectives_t future = objectivesAt(200, 9);
  bus.coordinator.publish(net::kObjectivesChannel, future);
  objectives_t beyond = objectivesAt(std::int64_t{1} << 40, 9);
  bus.coordinator.publish(net::kObjectivesChannel, beyond);
  bus.settle(agent);
  EXPECT_TRUE(commands.got.empty());  // still waiting for tick 0's objectives
  EXPECT_EQ(agent.endpoint().counters().rejectedInvalid, 2);
  objectives_t real = objectivesAt(0, 4);
  bus.coordinator.publish(net::kObjectivesChannel, real);
  bus.settle(agent);
  ASSERT_EQ(commands.got.size(), 1u);
  EXPECT_EQ(commands.got[0].objective_id, 4);
  EXPECT_EQ(commands.got[0].objective_x, 12.0);
}

// Forged commands overrode a robot's: one for agent 1 from agent 0's name, one for a tick
// cov-sim has not published (held, it made the real one "older" and agent 1 absent).
TEST(Forged, CommandsFromAnotherAgentOrForATickNotYetPublishedAreNotObeyed) {
  const Scenario sc = pair(200);
  Stage bus;
  SimNode sim(bus.lcm, sc, test::lockstep());
  Inbox<tick_t> ticks;
  ticks.listen(bus.listener, net::kTickChannel);
  status_t ready = statusOf(net::kCoordinatorName, -1, status_t::READY, -1);
  bus.coordinator.publish(net::kStatusChannel, ready);
  ready = statusOf(net::kAgentProcess, 0, status_t::READY, -1);
  bus.agent0.publish(net::kStatusChannel, ready);
  ready = statusOf(net::kAgentProcess, 1, status_t::READY, -1);
  bus.agent1.publish(net::kStatusChannel, ready);
  bus.settle(sim);
  ASSERT_EQ(ticks.got.size(), 1u);

  command_t c{};
  c.agent = 1;
  c.tick = 0;
  c.t = 0.0;
  c.uy = 5.0;
  c.power = 100.0;
  c.objective_id = -1;
  command_t hijack = c;
  bus.agent0.publish(net::kCommandChannel, hijack);  // agent 0's name, agent 1's robot
  command_t early = c;
  early.tick = 1;
  early.t = 0.1;
  bus.agent1.publish(net::kCommandChannel, early);
  bus.settle(sim);
  EXPECT_EQ(sim.endpoint().counters().rejectedInvalid, 2);

  command_t c0 = c, c1 = c;
  c0.agent = 0;
  c0.uy = 0.0;
  c0.ux = 1.0;
  c1.uy = -2.0;
  bus.agent0.publish(net::kCommandChannel, c0);
  bus.agent1.publish(net::kCommandChannel, c1);
  objectives_t obj = objectivesAt(0, -1);
  bus.coordinator.publish(net::kObjectivesChannel, obj);
  bus.settle(sim);
  ASSERT_EQ(sim.tick(), 1);
  ASSERT_EQ(ticks.got.size(), 2u);
  // ṗ = u over dt = 0.1: agent 1 moved by its own (0, −2), not the forged (0, 5).
  EXPECT_DOUBLE_EQ(ticks.got[1].poses[1].y, 4.8);
  EXPECT_DOUBLE_EQ(ticks.got[1].poses[0].x, 5.1);
}

// Far-future deltas grew every node from 54 to 237 MB: nothing is held for a step beyond the
// window, and a flood of names outside the team holds no per-sender state.
TEST(Forged, FarFutureDeltasAndUnknownSendersAreRefusedBeforeAnythingIsHeld) {
  const Scenario sc = pair(20000);
  Stage bus;
  CoordinatorNode coordinator(bus.lcm, sc, test::lockstep());
  tick_t t0 = tickAt(0, {}, 20000);
  bus.sim.publish(net::kTickChannel, t0);
  bus.settle(coordinator);
  // Before the flood: tick 0, the coordinator's own heartbeats and its own keyframe of tick 0
  // (it listens to keyframes too, to rebuild its map after a restart), on 3 streams.
  const std::int64_t received = coordinator.endpoint().counters().received;
  ASSERT_EQ(coordinator.endpoint().streams(), 3u);
  coverage_delta_t d{};
  d.prev_tick = -1;
  d.agent = 0;
  d.width = d.height = d.n = 1;
  d.cx0 = d.cy0 = 3;
  d.increments = {1.0};
  for (std::int64_t k = net::kTicksAhead + 1; k < net::kTicksAhead + 10001; ++k) {
    d.tick = k;
    d.stamp = static_cast<double>(k + 1) * 0.1;
    bus.agent0.publish(net::kDeltaChannel, d);
  }
  bus.settle(coordinator);
  EXPECT_EQ(coordinator.endpoint().counters().rejectedInvalid, 10000);

  status_t s = statusOf(net::kAgentProcess, 0, status_t::RUNNING, 0);
  s.mission = kMission;
  for (int i = 0; i < 1000; ++i) {
    s.sender = "intruder-" + std::to_string(i);
    s.seq = 0;
    bus.lcm.publish(net::kStatusChannel, &s);
    s.sender = net::agentName(2 + i);  // an agent's name beyond the team of 2
    bus.lcm.publish(net::kStatusChannel, &s);
  }
  bus.settle(coordinator);
  EXPECT_EQ(coordinator.endpoint().counters().rejectedInvalid, 12000);
  EXPECT_EQ(coordinator.endpoint().streams(), 3u);
  EXPECT_LE(coordinator.endpoint().counters().received, received + 1);  // a heartbeat at most
}

// Forged metrics replaced the reported summary: cov-launch keeps the first sample of a tick,
// and takes samples from cov-sim only.
TEST(Forged, MetricsFromAnotherSenderOrAgainForATickHeldDoNotReplaceTheSummary) {
  const Scenario sc = pair(200);
  Stage bus;
  team::RunCollector collector(bus.lcm, sc, kMission, kQueue);
  metrics_t m{};
  m.tick = 0;
  m.t = 0.0;
  m.total_ticks = 200;
  m.rms_error = 50.0;
  m.power = "variable";
  m.n_agents = 2;
  m.path_length = {0.0, 0.0};
  m.present = {true, true};
  bus.sim.publish(net::kMetricsChannel, m);
  metrics_t again = m;
  again.rms_error = 1.0;
  bus.sim.publish(net::kMetricsChannel, again);
  bus.agent0.publish(net::kMetricsChannel, again);
  metrics_t other = m;  // another mission length
  other.total_ticks = 100;
  bus.sim.publish(net::kMetricsChannel, other);
  while (bus.lcm.handleTimeout(0) > 0) {
  }
  EXPECT_EQ(collector.endpoint().counters().rejectedInvalid, 2);
  collector.finish();
  const report::RunResult r = collector.result(0.0);
  ASSERT_EQ(r.samples.size(), 1u);
  EXPECT_EQ(r.samples[0].rmsError, 50.0);
}

}  // namespace
}  // namespace cov
