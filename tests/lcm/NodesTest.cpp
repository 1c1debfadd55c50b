// The node classes on memq://. Each of SimNode, AgentNode and CoordinatorNode alone, with the
// test playing the rest of the team: what it publishes for given input. Then a whole team in
// which one agent sits behind a lossy link: it loses a delta, notices, rebuilds its map from
// the coordinator's keyframe and ends with the true map (docs/ARCHITECTURE.md "Keyframes").
#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/Endpoint.h>
#include <cov/net/ProcessNames.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <memory>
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
using test::lockstep;
using test::pump;
using test::Stage;
using test::team;
using test::tickOf;

/// Two agents at (5, 5) and (15, 5) on 20 × 10, 30 steps.
Scenario twoAgents() { return test::twoAgents(3.0); }

using test::commandOf;

/// A deposit of `value` on the single cell (cx, cy) over step `tick`.
coverage_delta_t cellDelta(int agent, std::int64_t tick, int cx, int cy, double value) {
  CoveragePatch p;
  p.stamp = static_cast<double>(tick + 1) * 0.1;
  p.cx0 = cx;
  p.cy0 = cy;
  p.width = 1;
  p.height = 1;
  p.increments = {value};
  coverage_delta_t d{};
  net::toMessage(p, agent, tick, d);
  return d;
}

objectives_t objectivesOf(std::int64_t tick, const std::vector<ObjectiveAssignment>& a) {
  objectives_t o{};
  net::toMessage(a, {}, tick, static_cast<double>(tick) * 0.1, o);
  return o;
}

TEST(SimNode, StepsOnlyWithEveryLiveAgentsCommandAndTheObjectivesOfAnObjectiveTick) {
  Stage stage;
  SimNode sim(stage.lcm, twoAgents(), lockstep());
  Endpoint &coordinator = stage.coordinator, &agent0 = stage.agent0, &agent1 = stage.agent1;
  Inbox<tick_t> ticks;
  Inbox<metrics_t> metrics;
  ticks.listen(stage.listener, net::kTickChannel);
  metrics.listen(stage.listener, net::kMetricsChannel);
  const auto settle = [&] { stage.settle(sim); };

  coordinator.publishStatus("cov-coordinator", -1, status_t::READY, -1);
  agent0.publishStatus("cov-agent", 0, status_t::READY, -1);
  settle();
  EXPECT_TRUE(ticks.got.empty());  // agent 1 is not ready yet
  agent1.publishStatus("cov-agent", 1, status_t::READY, -1);
  settle();
  ASSERT_EQ(ticks.got.size(), 1u);
  EXPECT_EQ(ticks.got[0].tick, 0);
  EXPECT_EQ(ticks.got[0].total_ticks, 30);
  EXPECT_EQ(ticks.got[0].poses[1].x, 15.0);  // the scenario's starts
  EXPECT_EQ(ticks.got[0].n_contributors, 0);

  // Both commands of tick 0; tick 0 is an objective tick, so the sim also waits for them.
  command_t c0 = commandOf(0, 0, Vec2(1, 0), 100.0), c1 = commandOf(1, 0, Vec2(0, -2), 300.0);
  agent0.publish(net::kCommandChannel, c0);
  agent1.publish(net::kCommandChannel, c1);
  settle();
  EXPECT_EQ(sim.tick(), 0);
  objectives_t o = objectivesOf(0, std::vector<ObjectiveAssignment>(2));
  coordinator.publish(net::kObjectivesChannel, o);
  settle();
  ASSERT_EQ(sim.tick(), 1);
  ASSERT_EQ(ticks.got.size(), 2u);
  const tick_t t1 = ticks.got[1];
  // ṗ = u over dt = 0.1: (5, 5) + 0.1·(1, 0) and (15, 5) + 0.1·(0, −2).
  EXPECT_DOUBLE_EQ(t1.poses[0].x, 5.1);
  EXPECT_DOUBLE_EQ(t1.poses[0].y, 5.0);
  EXPECT_DOUBLE_EQ(t1.poses[1].x, 15.0);
  EXPECT_DOUBLE_EQ(t1.poses[1].y, 4.8);
  EXPECT_EQ(t1.poses[1].vy, -2.0);
  for (const pose_t& p : t1.poses) {  // every pose carries its own tick's header
    EXPECT_EQ(p.seq, t1.seq);
    EXPECT_EQ(p.utime, t1.utime);
    EXPECT_EQ(p.sender, t1.sender);
    EXPECT_EQ(p.boot, t1.boot);
  }
  EXPECT_EQ(t1.boot, sim.endpoint().boot());
  EXPECT_GT(t1.boot, 0);
  EXPECT_EQ(t1.contributors, (std::vector<int>{0, 1}));
  ASSERT_FALSE(metrics.got.empty());
  EXPECT_EQ(metrics.got.back().tick, 1);
  EXPECT_DOUBLE_EQ(metrics.got.back().mean_power, 200.0);  // (100 + 300) / 2

  // Tick 1 (no objectives due): agent 1's command alone does not advance it. Its speed of 4
  // is limited to k = 3.
  c1 = commandOf(1, 1, Vec2(4, 0), 0.0);
  agent1.publish(net::kCommandChannel, c1);
  settle();
  EXPECT_EQ(sim.tick(), 1);
  c0 = commandOf(0, 1, Vec2(0, 0), 0.0);
  agent0.publish(net::kCommandChannel, c0);
  settle();
  ASSERT_EQ(sim.tick(), 2);
  ASSERT_EQ(ticks.got.size(), 3u);
  EXPECT_DOUBLE_EQ(ticks.got[2].poses[1].x, 15.3);  // 15 + 0.1·3
  EXPECT_DOUBLE_EQ(ticks.got[2].poses[1].vx, 3.0);
  EXPECT_DOUBLE_EQ(ticks.got[2].poses[0].x, 5.1);
  EXPECT_EQ(metrics.got.back().mean_power, 0.0);
}

// Realtime: the clock starts once every ready agent has answered tick 0 and the coordinator
// sent its objectives; until then tick 0 goes again (a tick 0 lost by every replica leaves none
// with a map to start from). Past the deadline it starts without the answers.
TEST(SimNode, RealtimeStartsItsClockOnceEveryReadyAgentHasAnsweredTickZero) {
  for (const bool answer : {true, false}) {
    SCOPED_TRACE(answer ? "answered" : "never answered");
    Stage stage;
    net::NodeOptions o = lockstep();
    o.mode = net::Mode::kRealtime;
    o.rtf = 100.0;  // a step every millisecond
    o.deadline = 0.3;
    SimNode sim(stage.lcm, twoAgents(), o);
    Inbox<tick_t> ticks;
    ticks.listen(stage.listener, net::kTickChannel);
    const auto runFor = [&](double seconds) {
      const double until = net::nowSeconds() + seconds;
      while (net::nowSeconds() < until) {
        stage.settle(sim);
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    };
    stage.coordinator.publishStatus("cov-coordinator", -1, status_t::READY, -1);
    stage.agent0.publishStatus("cov-agent", 0, status_t::READY, -1);
    stage.agent1.publishStatus("cov-agent", 1, status_t::READY, -1);
    runFor(0.1);  // 100 step periods, well inside the deadline
    EXPECT_EQ(sim.tick(), 0);
    ASSERT_GE(ticks.got.size(), 2u);  // tick 0, and tick 0 again
    for (const tick_t& t : ticks.got) EXPECT_EQ(t.tick, 0);
    if (answer) {
      command_t c0 = commandOf(0, 0, Vec2(1, 0), 100.0), c1 = commandOf(1, 0, Vec2(0, 1), 100.0);
      stage.agent0.publish(net::kCommandChannel, c0);
      stage.agent1.publish(net::kCommandChannel, c1);
      runFor(0.05);
      EXPECT_EQ(sim.tick(), 0);  // the coordinator has not shown it has tick 0
      objectives_t zero = objectivesOf(0, std::vector<ObjectiveAssignment>(2));
      stage.coordinator.publish(net::kObjectivesChannel, zero);
      runFor(0.05);
      EXPECT_GT(sim.tick(), 0);
    } else {
      runFor(0.35);  // past the deadline
      EXPECT_GT(sim.tick(), 0);
    }
  }
}

TEST(SimNode, StartedIntoARunningTeamResumesFromTheCoordinatorsKeyframe) {
  Stage stage;
  SimNode sim(stage.lcm, twoAgents(), lockstep());
  Inbox<tick_t> ticks;
  Inbox<repair_t> requests;
  ticks.listen(stage.listener, net::kTickChannel);
  requests.listen(stage.listener, net::kRepairChannel);
  // The team runs at tick 12 (a restart of cov-sim): no tick 0, a request for a keyframe.
  stage.coordinator.publishStatus("cov-coordinator", -1, status_t::RUNNING, 12);
  stage.agent0.publishStatus("cov-agent", 0, status_t::RUNNING, 12);
  stage.agent1.publishStatus("cov-agent", 1, status_t::RUNNING, 12);
  stage.settle(sim);
  EXPECT_TRUE(ticks.got.empty());
  ASSERT_EQ(requests.got.size(), 1u);
  EXPECT_EQ(requests.got[0].kind, std::int8_t{repair_t::KEYFRAME});
  EXPECT_EQ(requests.got[0].agent, -1);  // the coordinator's map

  // The coordinator's keyframe of tick 12 in one tile: Λ = 2 on cell (3, 2); agent 0's delta
  // of step 11 is in it, agent 1's last is of step 9; agent 0 at (6, 5) moving at (1, 0) after
  // 3.5 units, agent 1 absent at (15, 5) after 1.
  map_tile_t tile{};
  tile.keyframe = 12 * 256;
  tile.tick = 12;
  tile.t = 1.2;
  tile.tile_count = 1;
  tile.width = 20;
  tile.height = 10;
  tile.n = 200;
  tile.values.assign(200, 0.0);
  tile.values[2 * 20 + 3] = 2.0;
  tile.n_agents = 2;
  tile.applied_tick = {11, 9};
  tick_t at12 = tickOf(12, {Vec2(6, 5), Vec2(15, 5)}, {}, 30);
  tile.poses = at12.poses;
  tile.poses[0].vx = 1.0;
  tile.poses[0].path_length = 3.5;
  tile.poses[1].path_length = 1.0;
  tile.poses[1].present = false;
  stage.coordinator.publish(net::kMapTileChannel, tile);
  stage.settle(sim);
  EXPECT_EQ(sim.resumedAt(), 12);
  ASSERT_EQ(ticks.got.size(), 1u);
  const tick_t& again = ticks.got[0];  // tick 12 again, for the team to answer
  EXPECT_EQ(again.tick, 12);
  EXPECT_EQ(again.poses[0].x, 6.0);
  EXPECT_EQ(again.poses[0].vx, 1.0);
  EXPECT_EQ(again.poses[0].path_length, 3.5);
  EXPECT_FALSE(again.poses[1].present);
  EXPECT_EQ(again.contributors, std::vector<int>{0});  // applied_tick 11 = step 12 − 1
  EXPECT_EQ(sim.map().value(3, 2), 2.0);
  EXPECT_EQ(sim.map().time(), 1.2);

  // Agent 0's command of tick 12 is all it waits for (agent 1 absent, no objective tick):
  // (6, 5) + 0.1·(1, 0), 3.5 + 0.1 travelled; zero power deposits nothing, Λ decays.
  command_t c0 = commandOf(0, 12, Vec2(1, 0), 0.0);
  stage.agent0.publish(net::kCommandChannel, c0);
  stage.settle(sim);
  ASSERT_EQ(sim.tick(), 13);
  ASSERT_EQ(ticks.got.size(), 2u);
  EXPECT_DOUBLE_EQ(ticks.got[1].poses[0].x, 6.1);
  EXPECT_DOUBLE_EQ(ticks.got[1].poses[0].path_length, 3.6);
  EXPECT_EQ(ticks.got[1].poses[1].path_length, 1.0);
  EXPECT_NEAR(sim.map().value(3, 2), 2.0 * std::exp(twoAgents().A * 0.1), 1e-12);
}

TEST(AgentNode, ALateAgentAsksForAKeyframeAndTakesNoneOfATickBeforeItsFirst) {
  const Scenario sc = twoAgents();
  Stage stage;
  net::NodeOptions o = lockstep();
  o.agentId = 0;
  AgentNode agent(stage.lcm, sc, o);
  Inbox<repair_t> requests;
  requests.listen(stage.listener, net::kRepairChannel);
  tick_t t12 = tickOf(12, {Vec2(5, 5), Vec2(15, 5)}, {0, 1}, 30);
  stage.sim.publish(net::kTickChannel, t12);
  stage.settle(agent);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // past its 20 ms guard
  stage.settle(agent);
  ASSERT_EQ(requests.got.size(), 1u);  // at once, not at the next periodic keyframe
  EXPECT_EQ(requests.got[0].kind, std::int8_t{repair_t::KEYFRAME});
  EXPECT_EQ(requests.got[0].agent, -1);

  // A whole keyframe of tick 11, before the first tick it saw: the deltas of step 11 were sent
  // before it listened and are in no map it could build; refused. Then one of tick 12.
  map_tile_t tile{};
  tile.tick = 11;
  tile.keyframe = 11 * 256;
  tile.t = 1.1;
  tile.tile_count = 1;
  tile.width = 20;
  tile.height = 10;
  tile.n = 200;
  tile.values.assign(200, 3.0);
  tile.n_agents = 2;
  tile.applied_tick = {10, 10};
  tile.poses = tickOf(11, {Vec2(5, 5), Vec2(15, 5)}, {}, 30).poses;
  stage.coordinator.publish(net::kMapTileChannel, tile);
  stage.settle(agent);
  EXPECT_EQ(agent.map().value(3, 3), 0.0);
  tile.tick = 12;
  tile.keyframe = 12 * 256;
  tile.t = 1.2;
  tile.applied_tick = {11, 11};
  tile.poses = t12.poses;
  stage.coordinator.publish(net::kMapTileChannel, tile);
  stage.settle(agent);
  EXPECT_EQ(agent.map().value(3, 3), 3.0);
  EXPECT_EQ(agent.map().time(), 1.2);
}

TEST(AgentNode, AnswersATickWithItsDeltaThenItsCommandOnceTheObjectivesAndDeltasAreThere) {
  const Scenario sc = twoAgents();
  net::NodeOptions o = lockstep();
  o.agentId = 0;
  o.power = net::powerFromName("500");
  Stage stage;
  AgentNode agent(stage.lcm, sc, o);
  Endpoint &sim = stage.sim, &coordinator = stage.coordinator, &agent1 = stage.agent1;
  std::vector<std::string> order;
  Inbox<command_t> commands;
  Inbox<coverage_delta_t> deltas;
  commands.listen(stage.listener, net::kCommandChannel, &order);
  deltas.listen(stage.listener, net::kDeltaChannel, &order);
  const auto settle = [&] { stage.settle(agent); };
  const std::vector<Vec2> poses{Vec2(5, 5), Vec2(15, 5)};

  tick_t t = tickOf(0, poses, {}, 30);
  sim.publish(net::kTickChannel, t);
  settle();
  EXPECT_TRUE(commands.got.empty());  // an objective tick: it waits for the objectives
  std::vector<ObjectiveAssignment> a(2);
  a[0].point = Vec2(12, 5);
  a[0].objectiveId = 4;
  objectives_t obj = objectivesOf(0, a);
  coordinator.publish(net::kObjectivesChannel, obj);
  settle();
  ASSERT_EQ(commands.got.size(), 1u);
  ASSERT_EQ(deltas.got.size(), 1u);
  EXPECT_EQ(order, (std::vector<std::string>{net::kDeltaChannel, net::kCommandChannel}));
  const command_t c = commands.got[0];
  EXPECT_EQ(c.agent, 0);
  EXPECT_EQ(c.tick, 0);
  EXPECT_EQ(c.power, 500.0);  // the constant K
  // An uncovered footprint: ς = 1 (eq. 12), W_loc = 1 and W_glo = 0 (eqs. 13-14), and
  // u = k(1 − ς)(…) = 0 (eq. 16).
  EXPECT_EQ(c.varsigma, 1.0);
  EXPECT_EQ(c.w_loc, 1.0);
  EXPECT_EQ(c.w_glo, 0.0);
  EXPECT_EQ(c.ux, 0.0);
  EXPECT_EQ(c.uy, 0.0);
  EXPECT_EQ(c.objective_id, 4);
  EXPECT_TRUE(c.has_objective);
  EXPECT_EQ(c.objective_x, 12.0);
  EXPECT_EQ(c.objective_y, 5.0);
  const coverage_delta_t d = deltas.got[0];
  EXPECT_EQ(d.agent, 0);
  EXPECT_EQ(d.tick, 0);
  EXPECT_DOUBLE_EQ(d.stamp, 0.1);
  // α = K·σ̃ held over dt, integrated exactly (docs/MODEL.md §4), with σ̃ of unit integral in
  // dμ = dx/(πR²) (§1): Σ increments · h² = K·πR²·(B/−A)(1 − e^{A·dt}), h = 1, R = 2.
  double sum = 0.0;
  for (double v : d.increments) sum += v;
  const double kPi = std::acos(-1.0);
  EXPECT_NEAR(sum, 500.0 * kPi * 4.0 * (sc.B / -sc.A) * -std::expm1(sc.A * 0.1), 1e-12);

  // Tick 1 names both agents' deposits of step 0: it waits for agent 1's.
  t = tickOf(1, poses, {0, 1}, 30);
  sim.publish(net::kTickChannel, t);
  settle();
  EXPECT_EQ(commands.got.size(), 1u);
  coverage_delta_t other = cellDelta(1, 0, 17, 5, 2.0);
  agent1.publish(net::kDeltaChannel, other);
  settle();
  ASSERT_EQ(commands.got.size(), 2u);
  EXPECT_EQ(commands.got[1].tick, 1);
  EXPECT_EQ(agent.map().time(), 0.1);
  EXPECT_DOUBLE_EQ(agent.map().value(17, 5), 2.0);  // stamped t_1: added without decay
  const auto own = static_cast<std::size_t>((5 - d.cy0) * d.width + (5 - d.cx0));
  EXPECT_DOUBLE_EQ(agent.map().value(5, 5), d.increments[own]);  // and its own deposit
}

TEST(CoordinatorNode, PublishesObjectivesEveryPeriodAndKeyframesOfTheMapItKeeps) {
  const Scenario sc = twoAgents();
  net::NodeOptions o = lockstep();
  o.keyframeEvery = 2.0;  // 20 steps
  o.tileSize = 8;         // 20 × 10 in 3 × 2 tiles
  Stage stage;
  CoordinatorNode coordinator(stage.lcm, sc, o);
  Inbox<objectives_t> objectives;
  Inbox<map_tile_t> tiles;
  objectives.listen(stage.listener, net::kObjectivesChannel);
  tiles.listen(stage.listener, net::kMapTileChannel);
  const std::vector<Vec2> poses{Vec2(5, 5), Vec2(15, 5)};
  for (std::int64_t k = 0; k <= 30; ++k) {
    tick_t t = tickOf(k, poses, k == 1 ? std::vector<int>{0} : std::vector<int>{}, 30);
    stage.sim.publish(net::kTickChannel, t);
    if (k == 0) {
      coverage_delta_t d = cellDelta(0, 0, 3, 2, 1.0);  // agent 0's deposit of step 0
      stage.agent0.publish(net::kDeltaChannel, d);
    }
    stage.settle(coordinator);
  }
  // Every 10 steps, not at the last tick (no step is computed then).
  ASSERT_EQ(objectives.got.size(), 3u);
  EXPECT_EQ(objectives.got[0].tick, 0);
  EXPECT_EQ(objectives.got[1].tick, 10);
  EXPECT_EQ(objectives.got[2].tick, 20);
  // At t = 0 the whole grid is uncovered: one blob, of every cell, its centroid the centre.
  const objectives_t& first = objectives.got[0];
  ASSERT_EQ(first.n_blobs, 1);
  EXPECT_EQ(first.blob_cells[0], 200);
  EXPECT_DOUBLE_EQ(first.blob_x[0], 10.0);
  EXPECT_DOUBLE_EQ(first.blob_y[0], 5.0);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(first.objective_id[static_cast<std::size_t>(i)], first.blob_id[0]);

  // Keyframes at ticks 0 and 20, and the final map at 30: 6 tiles each, numbered from the
  // tick (tick·256, the first of its tick), each with the poses of its tick.
  ASSERT_EQ(tiles.got.size(), 18u);
  for (std::size_t i = 0; i < tiles.got.size(); ++i) {
    const std::int64_t tick = std::vector<std::int64_t>({0, 20, 30})[i / 6];
    EXPECT_EQ(tiles.got[i].keyframe, tick * 256) << i;
    EXPECT_EQ(tiles.got[i].tick, tick) << i;
    EXPECT_EQ(tiles.got[i].tile_index, static_cast<std::int32_t>(i % 6)) << i;
    ASSERT_EQ(tiles.got[i].poses.size(), 2u);
    EXPECT_EQ(tiles.got[i].poses[1].x, 15.0);
    EXPECT_EQ(tiles.got[i].poses[1].tick, tick);
  }
  // Cell (3, 2), in tile 0 (8 wide): agent 0's 1.0 of step 0, decayed by e^{A(t − 0.1)}
  // (eq. (1) without action, docs/MODEL.md §4).
  const map_tile_t& at20 = tiles.got[6];
  EXPECT_EQ(at20.applied_tick[0], 0);
  EXPECT_NEAR(at20.values[2 * 8 + 3], std::exp(sc.A * (2.0 - 0.1)), 1e-12);
  EXPECT_NEAR(coordinator.map().value(3, 2), std::exp(sc.A * (3.0 - 0.1)), 1e-12);

  // Asked for its map (repair_t KEYFRAME, agent -1: a restarted process), it publishes one at
  // once, the second of tick 30 (30·256 + 1); a request naming an agent is not for it.
  repair_t ask{};
  ask.kind = repair_t::KEYFRAME;
  ask.agent = 1;
  stage.agent0.publish(net::kRepairChannel, ask);
  stage.settle(coordinator);
  EXPECT_EQ(tiles.got.size(), 18u);
  ask.agent = -1;
  stage.agent0.publish(net::kRepairChannel, ask);
  stage.settle(coordinator);
  ASSERT_EQ(tiles.got.size(), 24u);
  EXPECT_EQ(tiles.got[18].keyframe, 30 * 256 + 1);
  EXPECT_EQ(tiles.got[23].tile_index, 5);
  EXPECT_EQ(tiles.got[18].values, tiles.got[12].values);
}

/// The link between the team's bus and a robot's own: every message crosses at once both
/// ways, except those `drop` picks (a lossy radio to one robot): it is given the channel, the
/// bytes and whether they go to the robot.
class LossyLink {
 public:
  using Drop = std::function<bool(const std::string&, const lcm::ReceiveBuffer*, bool)>;
  LossyLink(lcm::LCM& team, lcm::LCM& robot, Drop drop)
      : team_(team), robot_(robot), drop_(std::move(drop)) {
    team_.subscribe(".*", &LossyLink::fromTeam, this)->setQueueCapacity(kQueue);
    robot_.subscribe(".*", &LossyLink::fromRobot, this)->setQueueCapacity(kQueue);
  }
  /// The deltas `drop` picks on their way to the robot.
  LossyLink(lcm::LCM& team, lcm::LCM& robot, std::function<bool(const coverage_delta_t&)> drop)
      : LossyLink(team, robot, [drop](const std::string& ch, const lcm::ReceiveBuffer* b, bool in) {
          coverage_delta_t d;
          return in && ch == net::kDeltaChannel &&
                 d.decode(b->data, 0, static_cast<int>(b->data_size)) > 0 && drop(d);
        }) {}
  /// Dispatches what the robot was sent, which sends the team what the robot answers.
  void flush() {
    while (robot_.handleTimeout(0) > 0) {
    }
  }
  int dropped() const { return dropped_; }

 private:
  static std::string bytesOf(const lcm::ReceiveBuffer* rbuf) {
    return std::string(static_cast<const char*>(rbuf->data), rbuf->data_size);
  }
  // Each side also hears what the link itself published on it: skipped (the bytes, with their
  // sender and sequence number, are unique).
  static bool isEcho(std::deque<std::string>& sent, const std::string& bytes) {
    if (sent.empty() || sent.front() != bytes) return false;
    sent.pop_front();
    return true;
  }
  void fromTeam(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    std::string bytes = bytesOf(rbuf);
    if (isEcho(toTeam_, bytes)) return;
    if (drop_(channel, rbuf, true)) {
      ++dropped_;
      return;
    }
    robot_.publish(channel, rbuf->data, rbuf->data_size);
    toRobot_.push_back(std::move(bytes));
    flush();
  }
  void fromRobot(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    std::string bytes = bytesOf(rbuf);
    if (isEcho(toRobot_, bytes)) return;
    if (drop_(channel, rbuf, false)) {
      ++dropped_;
      return;
    }
    team_.publish(channel, rbuf->data, rbuf->data_size);
    toTeam_.push_back(std::move(bytes));
  }

  lcm::LCM& team_;
  lcm::LCM& robot_;
  Drop drop_;
  std::deque<std::string> toTeam_, toRobot_;
  int dropped_{0};
};

/// A drop of the first message on `channel` in direction `toRobot` whose decoded form `pick`
/// chooses; every later copy (a repair) crosses.
template <class Msg>
LossyLink::Drop dropFirst(const char* channel, bool toRobot, std::function<bool(const Msg&)> pick) {
  auto done = std::make_shared<bool>(false);
  return [=](const std::string& ch, const lcm::ReceiveBuffer* b, bool in) {
    if (*done || in != toRobot || ch != channel) return false;
    Msg m;
    if (m.decode(b->data, 0, static_cast<int>(b->data_size)) <= 0 || !pick(m)) return false;
    *done = true;
    return true;
  };
}

LossyLink::Drop nothing() {
  return [](const std::string&, const lcm::ReceiveBuffer*, bool) { return false; };
}

TEST(AgentNode, RebuildsItsMapFromAKeyframeAfterADeltaLostForGoodAndEndsWithTheTrueMap) {
  // Three agents on 40 × 20, 200 steps, keyframes every 50.
  const Scenario sc = team({Vec2(8, 10), Vec2(20, 10), Vec2(32, 10)}, 40, 20, 20.0);
  net::NodeOptions o = lockstep();
  o.deadline = 1.0;  // the wait for the lost delta, then cov-sim's for the agent that waits
  o.keyframeEvery = 5.0;
  o.tileSize = 16;
  lcm::LCM teamBus("memq://"), robotBus("memq://");
  SimNode sim(teamBus, sc, o);
  // Agent 1's deposit of step 20 never reaches agent 0 (the coordinator has it), nor does any
  // copy of it sent again on agent 0's requests (docs/ARCHITECTURE.md "Repair").
  LossyLink link(teamBus, robotBus,
                 [](const coverage_delta_t& d) { return d.agent == 1 && d.tick == 20; });
  CoordinatorNode coordinator(teamBus, sc, o);
  o.agentId = 0;
  AgentNode robot(robotBus, sc, o);
  std::vector<std::unique_ptr<AgentNode>> others;
  for (int i = 1; i < 3; ++i) {
    o.agentId = i;
    others.push_back(std::make_unique<AgentNode>(teamBus, sc, o));
  }
  const auto allDone = [&] {
    bool done = sim.done() && coordinator.done() && robot.done();
    for (const auto& a : others) done = done && a->done();
    return done;
  };
  const double start = net::nowSeconds();
  while (!allDone()) {
    // About a step per millisecond: keyframes 50 steps apart are then further apart in wall
    // time than the 20 ms an agent that lost its map waits before it trusts a keyframe.
    for (int i = 0; i < 10 && teamBus.handleTimeout(0) > 0; ++i) {
    }
    link.flush();
    sim.poll();
    coordinator.poll();
    robot.poll();
    for (auto& a : others) a->poll();
    link.flush();
    ASSERT_LT(net::nowSeconds() - start, 60.0) << "stalled at tick " << sim.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  // The first copy, then the owner's answers and the coordinator's (to a repeated request).
  EXPECT_GE(link.dropped(), 3);
  EXPECT_GE(robot.repair().requests, 2);
  EXPECT_EQ(robot.repair().repaired, 0);
  EXPECT_GE(robot.endpoint().counters().dropped, 1);  // gaps in the delta streams
  EXPECT_EQ(robot.resyncs(), 1);
  for (const auto& a : others) EXPECT_EQ(a->resyncs(), 0);
  // It decided until the loss (ticks 0..20) and again once rebuilt, not while it waited.
  EXPECT_GT(robot.decisions(), 100);
  EXPECT_LT(robot.decisions(), 200);
  const CoverageMap& truth = sim.map();
  ASSERT_EQ(robot.map().time(), truth.time());
  double worst = 0.0, coordinatorWorst = 0.0;
  for (std::size_t i = 0; i < truth.domain().cellCount(); ++i) {
    worst = std::max(worst, std::abs(robot.map().value(i) - truth.value(i)));
    coordinatorWorst =
        std::max(coordinatorWorst, std::abs(coordinator.map().value(i) - truth.value(i)));
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(coordinatorWorst, 1e-9);
  EXPECT_GT(truth.value(20, 10), 0.0);  // the team did cover something
}

/// What a lockstep team run gives: cov-sim's series and true map, every replica's map, and
/// the repair counters of the nodes behind the links.
struct TeamRun {
  std::vector<MetricsSample> series;  // cov-sim's metrics_t of each tick, the first copy
  std::vector<double> truth;
  std::vector<std::vector<double>> replicas;  // the coordinator's, then agents 0, 1, 2
  net::RepairCounters sim, coordinator, robot, agent1;
  std::int64_t robotResyncs{0};
  std::int64_t robotMissing{0}, coordinatorMissing{0};
  std::int64_t robotDecisions{0};
  int dropped{0};
  int robotDropped{0}, coordinatorDropped{0};
};

std::vector<double> valuesOf(const CoverageMap& m) {
  std::vector<double> v(m.domain().cellCount());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = m.value(i);
  return v;
}

/// Three agents on 40 × 20, 100 steps, lockstep; agent 0 (the robot) and the coordinator each
/// on a bus of its own behind a link that drops what `robotDrop` / `coordinatorDrop` pick. No
/// deadline runs out in a run that repairs its losses (5 s; a repair takes milliseconds).
/// Realtime: a step every 2 ms (rtf 50), the deadline 2 s, the drain 0.3 s.
TeamRun runTeam(LossyLink::Drop robotDrop, LossyLink::Drop coordinatorDrop,
                net::Mode mode = net::Mode::kLockstep) {
  const Scenario sc = team({Vec2(8, 10), Vec2(20, 10), Vec2(32, 10)}, 40, 20, 10.0);
  net::NodeOptions o = lockstep();
  o.mode = mode;
  o.rtf = 50.0;
  o.deadline = mode == net::Mode::kLockstep ? 5.0 : 2.0;
  o.keyframeEvery = 5.0;
  o.tileSize = 16;
  lcm::LCM teamBus("memq://"), robotBus("memq://"), coordinatorBus("memq://");
  SimNode sim(teamBus, sc, o);
  LossyLink robotLink(teamBus, robotBus, std::move(robotDrop));
  LossyLink coordinatorLink(teamBus, coordinatorBus, std::move(coordinatorDrop));
  CoordinatorNode coordinator(coordinatorBus, sc, o);
  Endpoint listener(teamBus, kMission, "test", kQueue);
  Inbox<metrics_t> metrics;
  metrics.listen(listener, net::kMetricsChannel);
  std::vector<std::unique_ptr<AgentNode>> agents;
  for (int i = 0; i < 3; ++i) {
    o.agentId = i;
    agents.push_back(std::make_unique<AgentNode>(i == 0 ? robotBus : teamBus, sc, o));
  }
  const auto allDone = [&] {
    bool done = sim.done() && coordinator.done();
    for (const auto& a : agents) done = done && a->done();
    return done;
  };
  const double start = net::nowSeconds();
  while (!allDone()) {
    for (int i = 0; i < 10 && teamBus.handleTimeout(0) > 0; ++i) {
    }
    robotLink.flush();
    coordinatorLink.flush();
    sim.poll();
    coordinator.poll();
    for (auto& a : agents) a->poll();
    robotLink.flush();
    coordinatorLink.flush();
    if (net::nowSeconds() - start > 30.0) {
      ADD_FAILURE() << "stalled at tick " << sim.tick();
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  TeamRun r;
  for (const metrics_t& m : metrics.got)
    if (m.tick == static_cast<std::int64_t>(r.series.size())) {
      r.series.emplace_back();
      net::fromMessage(m, r.series.back());
    }
  r.truth = valuesOf(sim.map());
  r.replicas.push_back(valuesOf(coordinator.map()));
  for (const auto& a : agents) r.replicas.push_back(valuesOf(a->map()));
  r.sim = sim.repair();
  r.coordinator = coordinator.repair();
  r.robot = agents[0]->repair();
  r.agent1 = agents[1]->repair();
  r.robotResyncs = agents[0]->resyncs();
  r.robotMissing = agents[0]->missingDeltas();
  r.coordinatorMissing = coordinator.missingDeltas();
  r.robotDecisions = agents[0]->decisions();
  r.robotDropped = robotLink.dropped();
  r.coordinatorDropped = coordinatorLink.dropped();
  r.dropped = r.robotDropped + r.coordinatorDropped;
  return r;
}

/// The run equals the lossless one bit for bit: cov-sim's every sample and its true map, and
/// every replica ends equal to the true map.
void expectSameRun(const TeamRun& lossy, const TeamRun& lossless) {
  ASSERT_EQ(lossy.series.size(), 101u);
  ASSERT_EQ(lossless.series.size(), 101u);
  for (std::size_t k = 0; k < lossy.series.size(); ++k) {
    const MetricsSample &a = lossy.series[k], &b = lossless.series[k];
    EXPECT_EQ(a.time, b.time) << k;
    EXPECT_EQ(a.error, b.error) << k;
    EXPECT_EQ(a.rmsError, b.rmsError) << k;
    EXPECT_EQ(a.meanPower, b.meanPower) << k;
    EXPECT_EQ(a.objectives, b.objectives) << k;
  }
  EXPECT_EQ(lossy.truth, lossless.truth);
  for (std::size_t i = 0; i < lossy.replicas.size(); ++i)
    EXPECT_EQ(lossy.replicas[i], lossy.truth) << "replica " << i;
  EXPECT_EQ(lossy.robotResyncs, 0);
  EXPECT_EQ(lossy.robotDecisions, 100);
  EXPECT_GT(lossless.truth[10 * 40 + 20], 0.0);  // the team did cover something
}

const TeamRun& losslessRun() {
  static const TeamRun r = runTeam(nothing(), nothing());
  return r;
}

TEST(Repair, ALostDeltaIsAskedForAgainAndEveryMapEndsExactlyEqual) {
  const TeamRun& clean = losslessRun();
  EXPECT_EQ(clean.dropped, 0);
  EXPECT_EQ(clean.robot.requests, 0);
  // Agent 1's deposit of step 20 is lost on its way to agent 0: it asks agent 1 for it.
  const TeamRun lossy = runTeam(dropFirst<coverage_delta_t>(net::kDeltaChannel, true,
                                                            [](const coverage_delta_t& d) {
                                                              return d.agent == 1 && d.tick == 20;
                                                            }),
                                nothing());
  EXPECT_EQ(lossy.dropped, 1);
  EXPECT_GE(lossy.robot.requests, 1);
  EXPECT_EQ(lossy.robot.repaired, 1);
  EXPECT_GE(lossy.agent1.answers, 1);  // the owner answers from its ring
  expectSameRun(lossy, clean);
}

LossyLink::Drop anyOf(std::vector<LossyLink::Drop> drops) {
  return [drops](const std::string& ch, const lcm::ReceiveBuffer* b, bool in) {
    for (const auto& d : drops)
      if (d(ch, b, in)) return true;
    return false;
  };
}

TEST(Repair, ALostTickCommandOrObjectivesAreSentAgainAndTheRunEqualsTheLosslessOne) {
  const TeamRun& clean = losslessRun();
  const auto tickNo = [](std::int64_t k) { return [k](const tick_t& t) { return t.tick == k; }; };
  const auto objectivesNo = [](std::int64_t k) {
    return [k](const objectives_t& o) { return o.tick == k; };
  };
  const TeamRun lossy = runTeam(
      anyOf({// Tick 30 never reaches agent 0: cov-sim, short of its command, sends it again.
             dropFirst<tick_t>(net::kTickChannel, true, tickNo(30)),
             // Agent 0's command of tick 40 is lost: the tick sent again, it sends it again.
             dropFirst<command_t>(net::kCommandChannel, false,
                                  [](const command_t& c) { return c.tick == 40; }),
             // The objectives of tick 50 never reach agent 0: it waits, cov-sim sends the
             // tick again, the coordinator its objectives.
             dropFirst<objectives_t>(net::kObjectivesChannel, true, objectivesNo(50))}),
      anyOf({// Tick 33 (no objectives) never reaches the coordinator: cov-sim steps on, and
             // the coordinator, seeing tick 34, asks for 33.
             dropFirst<tick_t>(net::kTickChannel, true, tickNo(33)),
             // The coordinator's objectives of tick 60 are lost on their way to the team.
             dropFirst<objectives_t>(net::kObjectivesChannel, false, objectivesNo(60))}));
  EXPECT_EQ(lossy.dropped, 5);
  EXPECT_GE(lossy.sim.resends, 3);  // ticks 30, 40, 50 and 60
  EXPECT_GE(lossy.sim.answers, 1);  // tick 33, asked for
  EXPECT_GE(lossy.coordinator.requests, 1);
  EXPECT_GE(lossy.coordinator.repaired, 1);
  EXPECT_GE(lossy.coordinator.answers, 2);  // its objectives of 50 and of 60 sent again
  EXPECT_GE(lossy.robot.answers, 1);        // its command of 40 sent again
  expectSameRun(lossy, clean);
}

TEST(Repair, RealtimeLostDeltasAreFoundByTheirSuccessorOrTheStatusAndEveryMapConverges) {
  // Agent 1's deltas of steps 20 to 29 and from 90 on (the tail: only agent 1's status at the
  // end tells of its last one) are lost on their way to agent 0, agent 2's from step 50 to 59
  // on their way to the coordinator; every copy sent again crosses.
  const auto firstCopies = [](int agent, std::int64_t from, std::int64_t to) {
    auto seen = std::make_shared<std::vector<std::int64_t>>();
    return [=](const std::string& ch, const lcm::ReceiveBuffer* b, bool in) {
      coverage_delta_t d;
      if (!in || ch != net::kDeltaChannel ||
          d.decode(b->data, 0, static_cast<int>(b->data_size)) <= 0 || d.agent != agent ||
          d.tick < from || d.tick > to ||
          std::find(seen->begin(), seen->end(), d.tick) != seen->end())
        return false;
      seen->push_back(d.tick);
      return true;
    };
  };
  const TeamRun r = runTeam(anyOf({firstCopies(1, 20, 29), firstCopies(1, 90, 1000)}),
                            firstCopies(2, 50, 59), net::Mode::kRealtime);
  // Up to 10 + 10 and 10: an agent that fell behind skips a step, and sends no delta for it.
  EXPECT_GE(r.robotDropped, 12);
  EXPECT_GE(r.coordinatorDropped, 5);
  EXPECT_GE(r.robot.requests, 2);
  EXPECT_EQ(r.robot.repaired, r.robotDropped);  // every one found, asked for and taken
  EXPECT_EQ(r.coordinator.repaired, r.coordinatorDropped);
  EXPECT_EQ(r.robotMissing, 0);
  EXPECT_EQ(r.coordinatorMissing, 0);
  EXPECT_EQ(r.robotResyncs, 0);
  // Every replica holds the same deltas: equal to rounding (1e-9·Λ*, Λ* = 50).
  for (std::size_t i = 1; i < r.replicas.size(); ++i)
    for (std::size_t c = 0; c < r.replicas[0].size(); ++c)
      ASSERT_NEAR(r.replicas[i][c], r.replicas[0][c], 5e-8) << "replica " << i << " cell " << c;
}

TEST(Repair, RealtimeTheLastTickLostOnTheWayToAnAgentIsSentAgainAndItsMapEndsWithTheOthers) {
  // Nobody answers the last tick, so only cov-sim's sending it again while it lingers brings
  // it: without, agent 0 would end a step short (its map a decay and the last deposits off).
  const TeamRun r = runTeam(
      dropFirst<tick_t>(net::kTickChannel, true, [](const tick_t& t) { return t.tick == 100; }),
      nothing(), net::Mode::kRealtime);
  EXPECT_EQ(r.robotDropped, 1);
  for (std::size_t i = 1; i < r.replicas.size(); ++i)
    for (std::size_t c = 0; c < r.replicas[0].size(); ++c)
      ASSERT_NEAR(r.replicas[i][c], r.replicas[0][c], 5e-8) << "replica " << i << " cell " << c;
}

}  // namespace
}  // namespace cov
