// The base adapter of examples/base-adapter/: wheel speeds of a differential-drive base from
// command_t's (v, ω), the commands of one agent followed and held at zero after the timeout,
// and the adapter on an LCM bus (memq://) with the receivers' checks and the team key.
#include <cov/net/Channels.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "BaseAdapter.h"
#include "lcm/MemqStage.h"

namespace cov::base {
namespace {

// ω_r = (v + ω·L/2)/r, ω_l = (v − ω·L/2)/r, worked by hand.
TEST(WheelSpeeds, FollowTheDifferentialDriveFormula) {
  const BaseGeometry base{0.4, 0.1};  // L = 0.4, r = 0.1
  // v = 0.5, ω = 1: ω·L/2 = 0.2, right (0.5 + 0.2)/0.1 = 7, left (0.5 − 0.2)/0.1 = 3.
  WheelSpeeds w = wheelSpeeds(0.5, 1.0, base);
  EXPECT_NEAR(w.right, 7.0, 1e-12);
  EXPECT_NEAR(w.left, 3.0, 1e-12);
  // Straight ahead: both 0.5/0.1 = 5.
  w = wheelSpeeds(0.5, 0.0, base);
  EXPECT_NEAR(w.right, 5.0, 1e-12);
  EXPECT_NEAR(w.left, 5.0, 1e-12);
  // Turning on the spot, clockwise (ω = −2): ∓2·0.2/0.1 = ∓4, the left wheel forward.
  w = wheelSpeeds(0.0, -2.0, base);
  EXPECT_NEAR(w.right, -4.0, 1e-12);
  EXPECT_NEAR(w.left, 4.0, 1e-12);
  // Backwards and left (v = −0.3, ω = 0.5) on L = 0.5, r = 0.05: ω·L/2 = 0.125,
  // right (−0.3 + 0.125)/0.05 = −3.5, left (−0.3 − 0.125)/0.05 = −8.5.
  w = wheelSpeeds(-0.3, 0.5, BaseGeometry{0.5, 0.05});
  EXPECT_NEAR(w.right, -3.5, 1e-12);
  EXPECT_NEAR(w.left, -8.5, 1e-12);
}

// What the base receives: v [units/time] and ω [rad/time] (u is for the logs here).
command_t commandOf(int agent, std::int64_t tick, double v, double omega) {
  command_t m{};
  m.agent = agent;
  m.tick = tick;
  m.t = static_cast<double>(tick) * 0.1;
  m.v = v;
  m.omega = omega;
  m.power = 300.0;
  m.objective_id = -1;
  return m;
}

TEST(CommandFollower, FollowsTheNewestCommandAndHoldsAtZeroAfterTheTimeout) {
  CommandFollower f(1, BaseGeometry{0.4, 0.1}, 0.5, 2.0);  // rtf 2: a time unit is 0.5 s
  CommandFollower::Output o = f.at(0.0);
  EXPECT_TRUE(o.holding);  // nothing yet
  EXPECT_EQ(o.tick, -1);
  EXPECT_EQ(o.wheels.right, 0.0);

  // v = 0.5 units/time, ω = 1 rad/time: 1 unit/s and 2 rad/s; 2·0.4/2 = 0.4, so right
  // (1 + 0.4)/0.1 = 14 rad/s, left (1 − 0.4)/0.1 = 6.
  ASSERT_TRUE(f.take(commandOf(1, 7, 0.5, 1.0), 10.0));
  o = f.at(10.2);
  EXPECT_FALSE(o.holding);
  EXPECT_EQ(o.tick, 7);
  EXPECT_NEAR(o.wheels.right, 14.0, 1e-12);
  EXPECT_NEAR(o.wheels.left, 6.0, 1e-12);
  EXPECT_FALSE(f.at(10.5).holding);  // exactly the timeout old: still followed

  EXPECT_FALSE(f.take(commandOf(0, 8, 1.0, 0.0), 10.3));  // another agent's
  EXPECT_FALSE(f.take(commandOf(1, 6, 1.0, 0.0), 10.3));  // an older tick (a late copy)
  EXPECT_EQ(f.at(10.3).tick, 7);

  o = f.at(10.51);  // the last command older than the timeout: zero
  EXPECT_TRUE(o.holding);
  EXPECT_EQ(o.wheels.right, 0.0);
  EXPECT_EQ(o.wheels.left, 0.0);
  EXPECT_EQ(o.tick, 7);

  ASSERT_TRUE(f.take(commandOf(1, 9, -0.25, 0.0), 11.0));  // back: −0.5 unit/s, −5 rad/s
  o = f.at(11.1);
  EXPECT_FALSE(o.holding);
  EXPECT_NEAR(o.wheels.right, -5.0, 1e-12);
  EXPECT_NEAR(o.wheels.left, -5.0, 1e-12);
}

std::string lineOf(const CommandFollower::Output& o) {
  const std::string path = std::string(COV_TEST_TMP_DIR) + "/line.txt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  writeLine(f, o);
  std::fclose(f);
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BaseAdapter, WritesTheDocumentedLine) {
  CommandFollower::Output o;
  EXPECT_EQ(lineOf(o), "wheels 0 0 hold -1\n");
  o.holding = false;
  o.tick = 12;
  o.wheels = {7.0, -3.25};
  EXPECT_EQ(lineOf(o), "wheels 7 -3.25 run 12\n");
}

// The adapter on the bus: agent 1's command from cov-agent-1 gives its wheels; another
// mission's, a forged sender's and agent 0's do not; silence past the timeout gives zero.
// Agent 1's base, L = 0.4, r = 0.1, a timeout of 0.5 s, on the stages' mission.
AdapterOptions agent1() {
  AdapterOptions o;
  o.agent = 1;
  o.base = BaseGeometry{0.4, 0.1};
  o.timeout = 0.5;
  o.mission = test::kMission;
  return o;
}

TEST(BaseAdapter, ACommandOnTheBusDrivesTheWheelsAndSilenceStopsThem) {
  test::Stage stage;
  const Scenario scenario = test::twoAgents(10.0);
  double clock = 100.0;
  const AdapterOptions o = agent1();
  BaseAdapter adapter(stage.lcm, scenario, o, [&clock] { return clock; });
  EXPECT_TRUE(adapter.output().holding);

  command_t m = commandOf(1, 3, 0.5, 1.0);  // (0.5 ± 0.2)/0.1: 7 and 3 rad/s
  stage.agent1.publish(net::kCommandChannel, m);
  test::pump(stage.lcm);
  EXPECT_TRUE(adapter.fresh());
  EXPECT_FALSE(adapter.fresh());  // said once
  CommandFollower::Output out = adapter.output();
  EXPECT_FALSE(out.holding);
  EXPECT_EQ(out.tick, 3);
  EXPECT_NEAR(out.wheels.right, 7.0, 1e-12);
  EXPECT_NEAR(out.wheels.left, 3.0, 1e-12);

  net::Endpoint other(stage.lcm, "another", net::agentName(1), test::kQueue);
  command_t fast = commandOf(1, 4, 3.0, 0.0);
  other.publish(net::kCommandChannel, fast);         // another mission
  stage.agent0.publish(net::kCommandChannel, fast);  // agent 1's command from cov-agent-0
  command_t zeros = commandOf(0, 4, 0.0, 0.0);
  stage.agent0.publish(net::kCommandChannel, zeros);  // agent 0's own
  command_t bad = commandOf(1, 4, std::nan(""), 0.0);
  stage.agent1.publish(net::kCommandChannel, bad);  // malformed
  test::pump(stage.lcm);
  EXPECT_FALSE(adapter.fresh());
  EXPECT_EQ(adapter.output().tick, 3);
  EXPECT_NEAR(adapter.output().wheels.right, 7.0, 1e-12);
  EXPECT_EQ(adapter.counters().rejectedMission, 1);
  EXPECT_EQ(adapter.counters().rejectedInvalid, 2);

  clock += 0.4;
  EXPECT_FALSE(adapter.output().holding);
  clock += 0.2;  // 0.6 s since the command
  out = adapter.output();
  EXPECT_TRUE(out.holding);
  EXPECT_EQ(out.wheels.right, 0.0);
  EXPECT_EQ(out.wheels.left, 0.0);
}

// With the team key: a sealed command moves the wheels, an unsealed one is refused.
TEST(BaseAdapter, WithTheTeamKeyTakesOnlySealedCommands) {
  lcm::LCM lcm("memq://");
  const Scenario scenario = test::twoAgents(10.0);
  const std::string keyPath = std::string(COV_TEST_TMP_DIR) + "/team.key";
  std::ofstream(keyPath) << net::TeamKey::generateHex();
  const auto key = net::TeamKey::load(keyPath);
  net::Endpoint sealed(lcm, test::kMission, net::agentName(0), test::kQueue, key);
  net::Endpoint unsealed(lcm, test::kMission, net::agentName(0), test::kQueue);
  double clock = 0.0;
  AdapterOptions o;
  o.agent = 0;
  o.base = BaseGeometry{0.5, 0.05};
  o.mission = test::kMission;
  o.key = key;
  BaseAdapter adapter(lcm, scenario, o, [&clock] { return clock; });

  command_t plain = commandOf(0, 1, 1.0, 0.0);
  unsealed.publish(net::kCommandChannel, plain);
  test::pump(lcm);
  EXPECT_TRUE(adapter.output().holding);
  EXPECT_EQ(adapter.counters().rejectedUnsigned, 1);

  command_t m = commandOf(0, 2, 0.1, 0.0);  // v = 0.1: 0.1/0.05 = 2 rad/s
  sealed.publish(net::kCommandChannel, m);
  test::pump(lcm);
  EXPECT_FALSE(adapter.output().holding);
  EXPECT_NEAR(adapter.output().wheels.left, 2.0, 1e-12);
}

// The base moved by its wheels, by hand: L = 0.4, r = 0.1; wheels 7 and 3 rad/s are v = 0.5,
// ω = 1 per wall second, an arc of radius 0.5: over 0.5 s from (1, 2), θ = 0, it reaches
// θ = 0.5 at (1 + 0.5·sin 0.5, 2 + 0.5·(1 − cos 0.5)), 0.25 along; at rtf 2 its velocity is
// 0.25 per time unit along θ. Equal wheels 5 and 5 go straight: 0.5·0.2 = 0.1 further.
// From (1, 2) at θ = 0 along the arc of radius 0.5 through the angle `a`.
void expectArc(const SimulatedBase& b, double a) {
  EXPECT_NEAR(b.pose().theta, a, 1e-15);
  EXPECT_NEAR(b.pose().p.x(), 1.0 + 0.5 * std::sin(a), 1e-15);
  EXPECT_NEAR(b.pose().p.y(), 2.0 + 0.5 * (1.0 - std::cos(a)), 1e-15);
  EXPECT_NEAR(b.pathLength(), 0.5 * a, 1e-15);
}

TEST(SimulatedBase, MovesAlongTheArcOfItsWheelsSlowedByItsSlip) {
  const BaseGeometry geometry{0.4, 0.1};
  SimulatedBase b(Pose{Vec2(1, 2), 0.0}, geometry, 0.0, 2.0);
  b.drive(WheelSpeeds{7.0, 3.0}, 0.5);
  expectArc(b, 0.5);
  EXPECT_NEAR(b.velocity().x(), 0.25 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(b.velocity().y(), 0.25 * std::sin(0.5), 1e-15);
  const Vec2 p = b.pose().p;
  b.drive(WheelSpeeds{5.0, 5.0}, 0.2);
  EXPECT_NEAR((b.pose().p - p).x(), 0.1 * std::cos(0.5), 1e-15);
  EXPECT_NEAR((b.pose().p - p).y(), 0.1 * std::sin(0.5), 1e-15);
  EXPECT_EQ(b.pose().theta, 0.5);
  EXPECT_NEAR(b.pathLength(), 0.35, 1e-15);
  b.drive(WheelSpeeds{}, 1.0);  // held
  EXPECT_NEAR((b.pose().p - p).norm(), 0.1, 1e-15);
  EXPECT_EQ(b.velocity().norm(), 0.0);

  // Slip 0.2: v = 0.4, ω = 0.8, the same radius 0.5; over 0.5 s the angle 0.4.
  SimulatedBase slipping(Pose{Vec2(1, 2), 0.0}, geometry, 0.2, 1.0);
  slipping.drive(WheelSpeeds{7.0, 3.0}, 0.5);
  expectArc(slipping, 0.4);
}

// --simulate-base on memq://: agent 1's unicycle starts where the scenario puts it (15, 5),
// heading 0.5; a command v = 0.5 (ω = 0) taken at 100 s moves it 0.5·0.5 = 0.25 along its
// heading until the 0.5 s timeout, then it stays; each pose goes out on COV_POSE from
// cov-robot-1 with the command's tick. A single integrator's base cannot be played.
TEST(BaseAdapter, PlaysTheRobotsBaseAndLocalisation) {
  test::Stage stage;
  Scenario scenario = test::twoAgents(10.0);
  double clock = 100.0;
  AdapterOptions o = agent1();
  o.simulateBase = true;
  EXPECT_THROW(BaseAdapter(stage.lcm, scenario, o, [&clock] { return clock; }),
               std::invalid_argument);
  scenario.classes[0].kinematics.model = KinematicsParams::kUnicycle;
  scenario.classes[0].headings = {0.0, 0.5};
  BaseAdapter adapter(stage.lcm, scenario, o, [&clock] { return clock; });
  test::Inbox<pose_t> poses;
  poses.listen(stage.listener, net::kPoseChannel);

  const pose_t& first = adapter.publishPose();
  EXPECT_EQ(first.x, 15.0);
  EXPECT_EQ(first.y, 5.0);
  EXPECT_EQ(first.theta, 0.5);
  EXPECT_EQ(first.tick, -1);
  command_t m = commandOf(1, 3, 0.5, 0.0);
  stage.agent1.publish(net::kCommandChannel, m);
  test::pump(stage.lcm);
  clock = 100.3;
  adapter.publishPose();
  clock = 101.0;  // past the timeout (100.5)
  adapter.publishPose();
  test::pump(stage.lcm);
  ASSERT_EQ(poses.got.size(), 3u);
  const pose_t& moving = poses.got[1];
  EXPECT_EQ(moving.sender, net::robotName(1));
  EXPECT_EQ(moving.agent, 1);
  EXPECT_EQ(moving.tick, 3);
  EXPECT_NEAR(moving.t, 0.3, 1e-15);
  EXPECT_TRUE(moving.present);
  EXPECT_NEAR(moving.x, 15.0 + 0.15 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(moving.y, 5.0 + 0.15 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(moving.vx, 0.5 * std::cos(0.5), 1e-12);
  const pose_t& held = poses.got[2];
  EXPECT_NEAR(held.x, 15.0 + 0.25 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(held.y, 5.0 + 0.25 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(held.path_length, 0.25, 1e-12);
  EXPECT_EQ(held.vx, 0.0);
  EXPECT_EQ(held.theta, 0.5);
  EXPECT_LT(poses.got[1].seq, held.seq);
}

}  // namespace
}  // namespace cov::base
