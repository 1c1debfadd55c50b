// What the node tests on memq:// share: the mission and queue they use, a team scenario, the
// lockstep options, and the stage around a node under test (an Endpoint for each role the
// test plays, and inboxes of what the node publishes).
#pragma once

#include <cov/net/Endpoint.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ProcessNames.h>
#include <cov/scenario/Scenario.h>

#include <cov/command_t.hpp>
#include <cov/tick_t.hpp>
#include <string>
#include <utility>
#include <vector>

namespace cov::test {

inline constexpr const char* kMission = "m";
inline constexpr int kQueue = 1 << 16;

/// Agents of footprint radius R = 2 at `starts` on a grid of unit cells from (0, 0) to
/// (width, height); dt = 0.1, objectives every 10 steps, Λ* = 50, A = −1/200, B = 1/400.
inline Scenario team(std::vector<Vec2> starts, double width, double height, double duration) {
  Scenario s;
  s.file = "<test>";
  s.name = "nodes";
  s.geometry.xMax = width;
  s.geometry.yMax = height;
  s.duration = duration;
  s.objectives.period = 1.0;
  AgentClass c;
  c.name = "robot";
  c.motion.radius = 2.0;
  c.count = static_cast<int>(starts.size());
  c.starts = std::move(starts);
  s.classes.push_back(c);
  return s;
}

/// Two agents at (5, 5) and (15, 5) on 20 × 10.
inline Scenario twoAgents(double duration) {
  return team({Vec2(5, 5), Vec2(15, 5)}, 20, 10, duration);
}

/// Lockstep on memq://, quiet, with a deadline no wait of these tests runs out (60 s).
inline net::NodeOptions lockstep(int agent = -1) {
  net::NodeOptions o;
  o.url = "memq://";
  o.mission = kMission;
  o.mode = net::Mode::kLockstep;
  o.quiet = true;
  o.deadline = 60.0;
  o.queueCapacity = kQueue;
  o.agentId = agent;
  return o;
}

/// Tick k of a mission of `total` ticks at t = 0.1·k: every agent at its pose, present.
inline tick_t tickOf(std::int64_t k, const std::vector<Vec2>& poses, std::vector<int> contributors,
                     std::int64_t total) {
  tick_t m{};
  m.tick = k;
  m.t = static_cast<double>(k) * 0.1;
  m.total_ticks = total;
  m.n_agents = static_cast<std::int32_t>(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    pose_t p{};
    p.agent = static_cast<std::int32_t>(i);
    p.tick = k;
    p.t = m.t;
    p.x = poses[i].x();
    p.y = poses[i].y();
    p.present = true;
    m.poses.push_back(p);
  }
  m.n_contributors = static_cast<std::int32_t>(contributors.size());
  m.contributors = std::move(contributors);
  return m;
}

/// Agent `agent`'s command of step `tick` (t = 0.1·tick): u, a single integrator's base
/// command (v = |u|, ω = 0) and K, no objective.
inline command_t commandOf(int agent, std::int64_t tick, Vec2 u, double power) {
  command_t c{};
  c.agent = agent;
  c.tick = tick;
  c.t = static_cast<double>(tick) * 0.1;
  c.ux = u.x();
  c.uy = u.y();
  c.v = u.norm();
  c.power = power;
  c.objective_id = -1;
  return c;
}

/// Delivers every message queued on `lcm`.
inline void pump(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

/// Every message of one type seen on a channel; `order`, when given, logs each one's channel.
template <class Msg>
struct Inbox {
  std::vector<Msg> got;
  std::vector<std::string>* order{nullptr};
  std::string channel;
  void on(const Msg& m) {
    got.push_back(m);
    if (order) order->push_back(channel);
  }
  void listen(net::Endpoint& e, const char* ch, std::vector<std::string>* log = nullptr) {
    channel = ch;
    order = log;
    e.subscribe<Msg>(ch, &Inbox::on, this);
  }
};

/// One memq bus and the team around the node under test: an Endpoint for each role the test
/// plays (cov-sim, the coordinator, agents 0 and 1) and one that listens.
struct Stage {
  lcm::LCM lcm{"memq://"};
  net::Endpoint sim{lcm, kMission, net::kSimName, kQueue};
  net::Endpoint coordinator{lcm, kMission, net::kCoordinatorName, kQueue};
  net::Endpoint agent0{lcm, kMission, net::agentName(0), kQueue};
  net::Endpoint agent1{lcm, kMission, net::agentName(1), kQueue};
  net::Endpoint listener{lcm, kMission, "test", kQueue};

  /// Delivers what is queued, lets `node` do its time-driven work, delivers what that sent.
  template <class Node>
  void settle(Node& node) {
    pump(lcm);
    node.poll();
    pump(lcm);
  }
};

}  // namespace cov::test
