// The base adapter of examples/base-adapter/: wheel speeds of a differential-drive base from
// command_t's (v, ω), the commands of one agent followed and held at zero after the timeout,
// and the adapter on an LCM bus (memq://) with the receivers' checks and the team key.
#include <cov/net/Channels.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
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
TEST(BaseAdapter, ACommandOnTheBusDrivesTheWheelsAndSilenceStopsThem) {
  test::Stage stage;
  const Scenario scenario = test::twoAgents(10.0);
  double clock = 100.0;
  AdapterOptions o;
  o.agent = 1;
  o.base = BaseGeometry{0.4, 0.1};
  o.timeout = 0.5;
  o.mission = test::kMission;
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

}  // namespace
}  // namespace cov::base
