// cov-sim --poses measured (docs/ROBOTS.md "The measured poses") on memq:// and the wall
// clock: the ticks carry the robots' own poses, from their localisations only; a stale or lost
// one makes its robot absent, with the tick it came in; lockstep is refused. The waits are
// generous upper bounds, the ages asserted lower bounds (a loaded machine only makes them later).
#include <AgentNode.h>
#include <SimNode.h>
#include <cov/motion/Kinematics.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "MemqStage.h"

namespace cov {
namespace {

using test::Inbox;
using test::Stage;

net::NodeOptions measured() {
  net::NodeOptions o = test::lockstep();
  o.mode = net::Mode::kRealtime;
  o.poses = net::Poses::kMeasured;
  o.rtf = 10.0;  // a step every 10 ms
  o.measuredTimeout = 0.2;
  return o;
}

pose_t poseOf(int agent, double x, double y, double theta) {
  pose_t p{};
  p.agent = agent;
  p.tick = -1;
  p.x = x;
  p.y = y;
  p.theta = theta;
  p.vx = 0.5;
  p.present = true;
  return p;
}

// Polls `sim` for `seconds` wall seconds, calling `each` before every poll.
template <class Each>
void runFor(Stage& stage, SimNode& sim, double seconds, Each each) {
  const double end = net::nowSeconds() + seconds;
  while (net::nowSeconds() < end) {
    each();
    stage.settle(sim);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

struct MeasuredTeam {
  Stage stage;
  net::Endpoint robot0{stage.lcm, test::kMission, net::robotName(0), test::kQueue};
  net::Endpoint robot1{stage.lcm, test::kMission, net::robotName(1), test::kQueue};
  SimNode sim{stage.lcm, test::twoAgents(1000.0), measured()};  // R = 2 on 20 × 10
  Inbox<tick_t> ticks;
  MeasuredTeam() {
    ticks.listen(stage.listener, net::kTickChannel);
    stage.coordinator.publishStatus("cov-coordinator", -1, status_t::READY, -1);
    stage.agent0.publishStatus("cov-agent", 0, status_t::READY, -1);
    stage.agent1.publishStatus("cov-agent", 1, status_t::READY, -1);
  }
  // Both agents answer every tick published so far: agent 0 with u = (1, 0), agent 1 with
  // (0, 1), which cov-sim must not integrate; the coordinator tick 0 (the clock waits for it).
  std::size_t answered{0};
  void answer() {
    for (; answered < ticks.got.size(); ++answered) {
      if (ticks.got[answered].tick == 0) {
        objectives_t obj{};
        net::toMessage(std::vector<ObjectiveAssignment>(2), {}, 0, 0.0, obj);
        stage.coordinator.publish(net::kObjectivesChannel, obj);
      }
      command_t c0 = test::commandOf(0, ticks.got[answered].tick, Vec2(1, 0), 0.0);
      command_t c1 = test::commandOf(1, ticks.got[answered].tick, Vec2(0, 1), 0.0);
      stage.agent0.publish(net::kCommandChannel, c0);
      stage.agent1.publish(net::kCommandChannel, c1);
    }
  }
};

TEST(SimNode, MeasuredPosesAreTheTicksPosesFromEachRobotsLocalisationOnly) {
  MeasuredTeam team;
  Stage& stage = team.stage;
  team.stage.settle(team.sim);
  EXPECT_TRUE(team.ticks.got.empty());  // every agent ready, no robot's pose yet

  pose_t p0 = poseOf(0, 6.0, 5.5, 0.25);
  team.robot0.publish(net::kPoseChannel, p0);
  pose_t forged = poseOf(1, 1.0, 1.0, 0.0);
  team.robot0.publish(net::kPoseChannel, forged);   // robot 0's localisation naming robot 1
  stage.agent1.publish(net::kPoseChannel, forged);  // agent 1 is not its localisation
  pose_t bad = poseOf(1, std::nan(""), 1.0, 0.0);
  team.robot1.publish(net::kPoseChannel, bad);
  pose_t off = poseOf(1, 22.5, 5.0, 0.0);  // 2.5 right of the domain, R = 2
  team.robot1.publish(net::kPoseChannel, off);
  team.stage.settle(team.sim);
  EXPECT_TRUE(team.ticks.got.empty());  // robot 1 has no pose yet
  EXPECT_EQ(team.sim.measured().offDomain, 1);
  EXPECT_EQ(team.sim.measured().taken, 1);
  EXPECT_EQ(team.sim.endpoint().counters().rejectedInvalid, 3);

  // Two poses of robot 1, the newer first: the older is not taken.
  pose_t older = poseOf(1, 21.5, 4.0, 4.0);  // 1.5 outside: within R; θ = 4 − 2π
  pose_t newer = poseOf(1, 14.0, 4.0, 4.0);
  team.robot1.stamp(net::kPoseChannel, older);
  team.robot1.stamp(net::kPoseChannel, newer);
  team.robot1.send(net::kPoseChannel, newer);
  team.robot1.send(net::kPoseChannel, older);
  team.stage.settle(team.sim);
  EXPECT_EQ(team.sim.measured().taken, 2);
  ASSERT_EQ(team.ticks.got.size(), 1u);
  const tick_t& t0 = team.ticks.got[0];
  EXPECT_EQ(t0.poses[0].x, 6.0);
  EXPECT_EQ(t0.poses[0].y, 5.5);
  EXPECT_EQ(t0.poses[0].theta, 0.25);
  EXPECT_EQ(t0.poses[0].vx, 0.5);
  EXPECT_EQ(t0.poses[1].x, 14.0);
  EXPECT_EQ(t0.poses[1].theta, 4.0 - 2.0 * M_PI);
  EXPECT_EQ(wrapAngle(4.0), 4.0 - 2.0 * M_PI);
  for (const pose_t& p : t0.poses) {
    EXPECT_TRUE(p.present);
    EXPECT_EQ(p.tick, 0);
  }

  // 0.5 s of steps with both robots' localisations publishing each poll, robot 0 moving by
  // 0.01 a pose: the ticks carry the newest pose, not the commands' integration.
  double x0 = 6.0;
  runFor(stage, team.sim, 0.5, [&] {
    team.answer();
    x0 += 0.01;
    pose_t a = poseOf(0, x0, 5.5, 0.25);
    pose_t b = poseOf(1, 14.0, 4.0, 0.0);
    team.robot0.publish(net::kPoseChannel, a);
    team.robot1.publish(net::kPoseChannel, b);
  });
  ASSERT_GT(team.ticks.got.size(), 10u);
  const tick_t& last = team.ticks.got.back();
  EXPECT_GT(last.tick, 10);
  EXPECT_EQ(last.poses[1].x, 14.0);
  EXPECT_EQ(last.poses[1].y, 4.0);  // agent 1 commanded (0, 1) all along
  EXPECT_GT(last.poses[0].x, 6.0);
  EXPECT_LE(last.poses[0].x, x0);
  EXPECT_EQ(last.poses[0].y, 5.5);
  for (const pose_t& p : last.poses) {
    EXPECT_TRUE(p.present);
    EXPECT_EQ(p.tick, last.tick);
  }
  EXPECT_EQ(team.sim.measured().stale, 0);

  // Robot 1's localisation falls silent for 0.6 s: absent once its pose is older than 0.2 s,
  // its pose of the tick it came in; robot 0 present throughout. Then it says it is lost.
  const std::int64_t silentAt = team.ticks.got.back().tick;
  const double silentFrom = net::nowSeconds();
  const std::int64_t silentUtime = net::nowUtime();
  runFor(stage, team.sim, 0.6, [&] {
    team.answer();
    pose_t a = poseOf(0, x0, 5.5, 0.25);
    team.robot0.publish(net::kPoseChannel, a);
  });
  ASSERT_GE(net::nowSeconds() - silentFrom, 0.6);
  EXPECT_EQ(team.sim.measured().stale, 1);
  const tick_t& silent = team.ticks.got.back();
  EXPECT_TRUE(silent.poses[0].present);
  EXPECT_FALSE(silent.poses[1].present);
  EXPECT_EQ(silent.poses[1].x, 14.0);
  EXPECT_LE(silent.poses[1].tick, silentAt);  // it came in before the silence
  EXPECT_EQ(silent.poses[1].t, static_cast<double>(silent.poses[1].tick) * 0.1);
  EXPECT_GT(silent.tick - silent.poses[1].tick, 20);  // more than 0.2 s of steps ago
  // Present in no tick sent more than 0.2 s after its last pose came (before silentUtime;
  // 0.05 s more for the two clocks the stamps and the timeout are read from).
  int past = 0;
  for (const tick_t& t : team.ticks.got)
    if (t.utime - silentUtime > 250000) {
      EXPECT_FALSE(t.poses[1].present) << t.tick;
      ++past;
    }
  EXPECT_GT(past, 0);

  // Back: present again, at its new pose.
  runFor(stage, team.sim, 0.2, [&] {
    team.answer();
    pose_t a = poseOf(0, x0, 5.5, 0.25);
    pose_t b = poseOf(1, 13.0, 4.0, 0.0);
    team.robot0.publish(net::kPoseChannel, a);
    team.robot1.publish(net::kPoseChannel, b);
  });
  const tick_t& back = team.ticks.got.back();
  EXPECT_TRUE(back.poses[1].present);
  EXPECT_EQ(back.poses[1].x, 13.0);
  EXPECT_EQ(back.poses[1].tick, back.tick);

  // A localisation that says it is lost: absent at the next step.
  pose_t lost = poseOf(1, 12.0, 4.0, 0.0);
  lost.present = false;
  team.robot1.publish(net::kPoseChannel, lost);
  runFor(stage, team.sim, 0.1, [&] {
    team.answer();
    pose_t a = poseOf(0, x0, 5.5, 0.25);
    team.robot0.publish(net::kPoseChannel, a);
  });
  EXPECT_EQ(team.sim.measured().lost, 1);
  EXPECT_EQ(team.sim.measured().stale, 2);
  EXPECT_FALSE(team.ticks.got.back().poses[1].present);
  EXPECT_EQ(team.ticks.got.back().poses[1].x, 13.0);  // the last pose it gave
}

// A tick whose pose of the agent is of an older tick (a stale measured pose): the agent's own
// pose is that much older. Agent 0, rtf 1, --pose-timeout 0.2: a pose 0.5 s behind its tick
// is no pose to move from: no command of that tick, a zero one at once.
TEST(AgentNode, AnOwnPoseOfAnOlderTickIsAsOldAsTheTicksBetween) {
  net::NodeOptions o = test::lockstep(0);
  o.mode = net::Mode::kRealtime;
  o.power = net::powerFromName("500");
  o.poseTimeout = 0.2;
  Stage stage;
  AgentNode agent(stage.lcm, test::twoAgents(30.0), o);
  Inbox<command_t> commands;
  commands.listen(stage.listener, net::kCommandChannel);
  const std::vector<Vec2> poses{Vec2(5, 5), Vec2(15, 5)};
  tick_t t0 = test::tickOf(0, poses, {}, 300);
  stage.sim.publish(net::kTickChannel, t0);
  stage.settle(agent);
  ASSERT_EQ(commands.got.size(), 1u);
  EXPECT_EQ(commands.got[0].power, 500.0);

  tick_t t5 = test::tickOf(5, poses, {0}, 300);
  t5.poses[0].tick = 0;  // 0.5 s before tick 5
  t5.poses[0].t = 0.0;
  t5.poses[0].present = false;
  stage.sim.publish(net::kTickChannel, t5);
  stage.settle(agent);
  stage.settle(agent);
  ASSERT_EQ(commands.got.size(), 2u);
  const command_t& z = commands.got[1];
  EXPECT_EQ(z.tick, 0);  // the zero command of its last decision, not a decision of tick 5
  EXPECT_EQ(z.power, 0.0);
  EXPECT_EQ(z.v, 0.0);
  EXPECT_EQ(z.ux, 0.0);
  EXPECT_EQ(agent.stopCommands(), 1);
  EXPECT_EQ(agent.decisions(), 1);

  tick_t t6 = test::tickOf(6, poses, {}, 300);  // its pose of tick 6 again
  stage.sim.publish(net::kTickChannel, t6);
  stage.settle(agent);
  ASSERT_EQ(commands.got.size(), 3u);
  EXPECT_EQ(commands.got[2].tick, 6);
  EXPECT_EQ(commands.got[2].power, 500.0);
  EXPECT_EQ(agent.decisions(), 2);
}

TEST(SimNode, MeasuredPosesRefuseLockstep) {
  net::NodeOptions o = measured();
  o.mode = net::Mode::kLockstep;
  Stage stage;
  EXPECT_THROW(SimNode(stage.lcm, test::twoAgents(10.0), o), std::invalid_argument);
  const char* argv[] = {"cov-sim", "s.ini", "--poses", "measured"};
  try {
    net::parseNodeOptions(4, const_cast<char**>(argv), false);
    FAIL() << "lockstep with measured poses accepted";
  } catch (const net::UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--poses measured needs --mode realtime", 0), 0u)
        << e.what();
  }
  const char* realtime[] = {"cov-sim", "s.ini", "--poses", "measured", "--mode", "realtime"};
  const net::NodeOptions ok = net::parseNodeOptions(6, const_cast<char**>(realtime), false);
  EXPECT_EQ(ok.poses, net::Poses::kMeasured);
  EXPECT_EQ(ok.measuredTimeout, 0.5);
  const std::vector<std::string> handed = net::nodeArguments(ok);
  EXPECT_NE(std::find(handed.begin(), handed.end(), "measured"), handed.end());
  const char* plain[] = {"cov-sim", "s.ini"};
  const std::vector<std::string> none =
      net::nodeArguments(net::parseNodeOptions(2, const_cast<char**>(plain), false));
  EXPECT_EQ(std::find(none.begin(), none.end(), "--poses"), none.end());
}

}  // namespace
}  // namespace cov
