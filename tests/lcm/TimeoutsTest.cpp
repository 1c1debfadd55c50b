// The safe stop of docs/ARCHITECTURE.md "Realtime", on the real nodes over memq:// and the
// wall clock: an agent whose own pose is older than --pose-timeout commands zero speed and
// power; cov-sim holds still a robot whose last command is older than --deadline. The times
// asserted are lower bounds taken from the messages' own stamps (a loaded machine only makes
// them later), the waits generous upper bounds.
#include <AgentNode.h>
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "MemqStage.h"

namespace cov {
namespace {

using test::Inbox;
using test::Stage;
using test::tickOf;

net::NodeOptions realtime(int agent = -1) {
  net::NodeOptions o = test::lockstep(agent);
  o.mode = net::Mode::kRealtime;
  return o;
}

void sleepFor(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

// Polls `node` until `done` or `limit` wall seconds.
template <class Node, class Done>
bool settleUntil(Stage& stage, Node& node, double limit, Done done) {
  const double end = net::nowSeconds() + limit;
  while (!done()) {
    if (net::nowSeconds() > end) return false;
    stage.settle(node);
    sleepFor(0.002);
  }
  return true;
}

// Agent 0 of two, K = 500, with a pose timeout, and what it commands.
struct AgentUnderTest {
  static net::NodeOptions options(net::NodeOptions o, double poseTimeout) {
    o.power = net::powerFromName("500");
    o.poseTimeout = poseTimeout;
    return o;
  }
  AgentUnderTest(const net::NodeOptions& o, double poseTimeout)
      : agent(stage.lcm, test::twoAgents(30.0), options(o, poseTimeout)) {
    commands.listen(stage.listener, net::kCommandChannel);
  }
  Stage stage;
  AgentNode agent;
  Inbox<command_t> commands;
};

TEST(AgentNode, ItsOwnPoseOlderThanThePoseTimeoutGivesZeroCommandsAgainEveryTimeout) {
  AgentUnderTest a(realtime(0), 0.2);
  Stage& stage = a.stage;
  AgentNode& agent = a.agent;
  Inbox<command_t>& commands = a.commands;
  const std::vector<Vec2> poses{Vec2(5, 5), Vec2(15, 5)};

  tick_t t0 = tickOf(0, poses, {}, 300);
  stage.sim.publish(net::kTickChannel, t0);
  stage.settle(agent);  // realtime: no wait for the objectives
  ASSERT_EQ(commands.got.size(), 1u);
  EXPECT_EQ(commands.got[0].power, 500.0);
  EXPECT_EQ(commands.got[0].tick, 0);

  // No tick for 0.2 s: a zero command, then one more every 0.2 s.
  ASSERT_TRUE(settleUntil(stage, agent, 5.0, [&] { return commands.got.size() >= 3; }));
  for (std::size_t i = 1; i < 3; ++i) {
    const command_t& z = commands.got[i];
    EXPECT_EQ(z.agent, 0);
    EXPECT_EQ(z.tick, 0);  // the last tick it had: cov-sim takes nothing new from it
    EXPECT_EQ(z.ux, 0.0);
    EXPECT_EQ(z.uy, 0.0);
    EXPECT_EQ(z.v, 0.0);
    EXPECT_EQ(z.omega, 0.0);
    EXPECT_EQ(z.power, 0.0);
    // utime: µs of publication; the tick came just before the first command.
    EXPECT_GE(z.utime - commands.got[i - 1].utime, 190000) << i;
  }
  EXPECT_EQ(agent.stopCommands(), 2);

  // A pose again: a real command, and no zero one until the pose is 0.2 s old again.
  tick_t t1 = tickOf(1, poses, {0}, 300);
  stage.sim.publish(net::kTickChannel, t1);
  stage.settle(agent);
  ASSERT_EQ(commands.got.size(), 4u);
  EXPECT_EQ(commands.got[3].tick, 1);
  EXPECT_EQ(commands.got[3].power, 500.0);
  ASSERT_TRUE(settleUntil(stage, agent, 5.0, [&] { return commands.got.size() >= 5; }));
  EXPECT_EQ(commands.got[4].power, 0.0);
  EXPECT_GE(commands.got[4].utime - commands.got[3].utime, 190000);
}

TEST(AgentNode, InLockstepItWaitsWithoutAZeroCommand) {
  AgentUnderTest a(test::lockstep(0), 0.05);
  Stage& stage = a.stage;
  AgentNode& agent = a.agent;
  Inbox<command_t>& commands = a.commands;
  tick_t t0 = tickOf(0, {Vec2(5, 5), Vec2(15, 5)}, {}, 300);
  stage.sim.publish(net::kTickChannel, t0);
  objectives_t obj{};
  net::toMessage(std::vector<ObjectiveAssignment>(2), {}, 0, 0.0, obj);
  stage.coordinator.publish(net::kObjectivesChannel, obj);
  stage.settle(agent);
  ASSERT_EQ(commands.got.size(), 1u);
  EXPECT_FALSE(settleUntil(stage, agent, 0.3, [&] { return commands.got.size() > 1; }));
  EXPECT_EQ(agent.stopCommands(), 0);
}

TEST(SimNode, RealtimeHoldsStillARobotWhoseLastCommandIsOlderThanTheDeadline) {
  net::NodeOptions o = realtime();
  o.rtf = 10.0;  // a step every 10 ms
  o.deadline = 0.3;
  Stage stage;
  SimNode sim(stage.lcm, test::twoAgents(1000.0), o);
  Inbox<tick_t> ticks;
  ticks.listen(stage.listener, net::kTickChannel);
  stage.coordinator.publishStatus("cov-coordinator", -1, status_t::READY, -1);
  stage.agent0.publishStatus("cov-agent", 0, status_t::READY, -1);
  stage.agent1.publishStatus("cov-agent", 1, status_t::READY, -1);
  stage.settle(sim);
  ASSERT_EQ(ticks.got.size(), 1u);

  // Agent 0 answers every tick with u = (1, 0); agent 1 answers tick 0 with u = (0, 1), then
  // falls silent.
  const auto command = [&](int agent, std::int64_t tick, Vec2 u) {
    command_t c = test::commandOf(agent, tick, u, 0.0);
    (agent == 0 ? stage.agent0 : stage.agent1).publish(net::kCommandChannel, c);
  };
  command(1, 0, Vec2(0, 1));
  const std::int64_t silentUtime = net::nowUtime();
  std::size_t answered = 0;
  const double silentFrom = net::nowSeconds();
  const auto answerAgent0 = [&] {
    for (; answered < ticks.got.size(); ++answered)
      command(0, ticks.got[answered].tick, Vec2(1, 0));
  };
  // 1.5 s: far beyond the 0.3 s deadline, and 150 steps at rtf 10 (fewer under load).
  settleUntil(stage, sim, 1.5, [&] {
    answerAgent0();
    return false;
  });
  ASSERT_GE(net::nowSeconds() - silentFrom, 1.5);
  ASSERT_GT(ticks.got.size(), 20u);
  const pose_t last1 = ticks.got.back().poses[1];
  EXPECT_FALSE(last1.present);
  EXPECT_EQ(last1.vy, 0.0);
  // Held still: the same position in every tick of the last 0.5 s (steps after the deadline).
  const std::int64_t lastUtime = ticks.got.back().utime;
  int held = 0;
  for (const tick_t& t : ticks.got)
    if (lastUtime - t.utime <= 500000) {
      EXPECT_EQ(t.poses[1].y, last1.y);
      EXPECT_FALSE(t.poses[1].present);
      ++held;
    }
  EXPECT_GE(held, 1);
  // It moved by u·dt in each step it was present, the first included, and only in steps
  // taken within the deadline of its command (published at once after the step: 0.1 s of
  // margin for the stamp). A tick comes more than once (sent again for agent 1's missing
  // command, "Repair"): each counts once.
  int moved = 0;
  std::int64_t lastPresent = 0, counted = 0;
  for (const tick_t& t : ticks.got)
    if (t.tick > counted && t.poses[1].present) {
      counted = t.tick;
      ++moved;
      lastPresent = t.utime;
    }
  EXPECT_TRUE(ticks.got[1].poses[1].present);
  EXPECT_NEAR(last1.y, 5.0 + 0.1 * moved, 1e-9);
  EXPECT_LE(lastPresent - silentUtime, 400000);
  // Agent 0, answering, kept moving.
  EXPECT_TRUE(ticks.got.back().poses[0].present);
  EXPECT_GT(ticks.got.back().poses[0].x, 5.0 + 1.0);
}

}  // namespace
}  // namespace cov
