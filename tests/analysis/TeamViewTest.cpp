// TeamView: the mission as the team saw it, rebuilt from hand-made messages. Every expected
// value is worked out by hand in the comments.
#include <cov/analysis/TeamView.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cov::analysis {
namespace {

// A 2 × 1 domain of 4 × 2 cells (h = 0.5, h² = 0.25, ∫Φ dx = 8·0.25 = 2), Λ* = 10, Φ = 1,
// dt = 1 and A = −ln 2, so that the map halves at every step; two steps. Agent 0: R = 0.5,
// k = 1; agent 1: R = 0.75, k = 2.
Scenario tinyScenario() {
  Scenario s;
  s.file = "<test>";
  s.name = "tiny";
  s.geometry = {0.0, 2.0, 0.0, 1.0, 0.5};
  s.A = -std::log(2.0);
  s.target.value = 10.0;
  s.dt = 1.0;
  s.duration = 2.0;
  for (const auto& [name, radius, speed] :
       {std::tuple{"slow", 0.5, 1.0}, std::tuple{"fast", 0.75, 2.0}}) {
    AgentClass c;
    c.name = name;
    c.count = 1;
    c.motion.radius = radius;
    c.motion.maxSpeed = speed;
    s.classes.push_back(c);
  }
  return s;
}

// Agent `agent`'s deposit over step `tick`: `value` on the one cell (cx, cy).
coverage_delta_t delta(int agent, std::int64_t tick, int cx, int cy, double value) {
  coverage_delta_t m;
  m.agent = agent;
  m.tick = tick;
  m.prev_tick = -1;
  m.stamp = static_cast<double>(tick + 1);  // t_k + dt
  m.cx0 = cx;
  m.cy0 = cy;
  m.width = 1;
  m.height = 1;
  m.n = 1;
  m.increments = {value};
  return m;
}

command_t command(int agent, std::int64_t tick, double power, double ux, double uy) {
  command_t m;
  m.agent = agent;
  m.tick = tick;
  m.t = static_cast<double>(tick);
  m.power = power;
  m.ux = ux;
  m.uy = uy;
  return m;
}

pose_t pose(int agent, std::int64_t tick, double x, double y, double vx, double vy) {
  pose_t p;
  p.agent = agent;
  p.tick = tick;
  p.t = static_cast<double>(tick);
  p.x = x;
  p.y = y;
  p.vx = vx;
  p.vy = vy;
  p.present = true;
  return p;
}

tick_t tick(std::int64_t k, std::vector<pose_t> poses, std::vector<int> contributors) {
  tick_t m;
  m.tick = k;
  m.t = static_cast<double>(k);
  m.total_ticks = 2;
  m.n_agents = static_cast<std::int32_t>(poses.size());
  m.poses = std::move(poses);
  m.n_contributors = static_cast<std::int32_t>(contributors.size());
  m.contributors = std::move(contributors);
  return m;
}

// Tick k's objectives. With `oneBlob`: objective 7 at (1.5, 0.5), 3 cells, agent 0's; else
// none. Agent 1 never has one.
objectives_t objectives(std::int64_t k, bool oneBlob) {
  objectives_t m;
  m.tick = k;
  m.t = static_cast<double>(k);
  m.n_agents = 2;
  m.objective_id = {oneBlob ? 7 : -1, -1};
  m.has_point = {oneBlob, false};
  m.point_x = {oneBlob ? 1.5 : 0.0, 0.0};
  m.point_y = {oneBlob ? 0.5 : 0.0, 0.0};
  m.n_blobs = 0;  // LCM leaves the counts of a new message uninitialised
  if (oneBlob) {
    m.n_blobs = 1;
    m.blob_id = {7};
    m.blob_x = {1.5};
    m.blob_y = {0.5};
    m.blob_cells = {3};
    m.blob_error = {12.5};
    m.blob_born = {0.0};
  }
  return m;
}

constexpr double kTol = 1e-12;

// Without cov-sim (robots): a step is complete when both agents' deltas are in; positions are
// the centres of the agents' last deltas, path lengths the commanded speeds limited to k.
TEST(TeamView, RebuildsMapErrorPowerObjectivesAndPathsFromTheAgentsMessages) {
  const Scenario sc = tinyScenario();
  TeamView v(sc, 1.0);
  int steps = 0;
  v.onStep = [&](const TeamView&) { ++steps; };

  // Step 0: commands, the objectives of tick 0, then the two deltas.
  v.onCommand(command(0, 0, 100.0, 3.0, 4.0));  // |u| = 5 > k = 1: 1 unit travelled
  v.onCommand(command(1, 0, 300.0, 0.3, 0.4));  // |u| = 0.5
  v.onObjectives(objectives(0, true));
  // Tick 1's update may come before step 0 is complete: step 0 still has tick 0's.
  v.onObjectives(objectives(1, false));
  v.onDelta(delta(0, 0, 0, 0, 4.0));
  EXPECT_TRUE(v.synced());  // tick 0's delta: the map starts empty at t = 0
  EXPECT_EQ(v.tick(), 0);   // agent 1's delta of step 0 is still missing
  v.onDelta(delta(1, 0, 3, 1, 8.0));
  ASSERT_EQ(v.tick(), 1);
  // Λ(1) = 0·½ + deposits: 4 at (0, 0), 8 at (3, 1).
  EXPECT_NEAR(v.map().value(0, 0), 4.0, kTol);
  EXPECT_NEAR(v.map().value(3, 1), 8.0, kTol);
  EXPECT_NEAR(v.map().value(1, 0), 0.0, kTol);
  ASSERT_EQ(v.objectives().size(), 1u);
  EXPECT_EQ(v.objectives()[0].id, 7);
  EXPECT_DOUBLE_EQ(v.objectives()[0].position.x(), 1.5);
  EXPECT_DOUBLE_EQ(v.objectives()[0].position.y(), 0.5);
  EXPECT_EQ(v.objectives()[0].cells, 3u);
  EXPECT_DOUBLE_EQ(v.objectives()[0].error, 12.5);
  EXPECT_EQ(v.agents()[0].objectiveId, 7);
  ASSERT_TRUE(v.agents()[0].objectivePoint.has_value());
  EXPECT_DOUBLE_EQ(v.agents()[0].objectivePoint->x(), 1.5);
  EXPECT_EQ(v.agents()[1].objectiveId, -1);
  EXPECT_FALSE(v.agents()[1].objectivePoint.has_value());

  // Step 1: agent 0 deposits 2 at (0, 0), agent 1 6 at (1, 0); tick 1 has no objective.
  v.onCommand(command(0, 1, 500.0, 0.6, 0.0));  // 0.6
  v.onCommand(command(1, 1, 700.0, 0.0, 0.2));  // 0.2
  v.onDelta(delta(0, 1, 0, 0, 2.0));
  v.onDelta(delta(1, 1, 1, 0, 6.0));
  ASSERT_EQ(v.tick(), 2);
  EXPECT_TRUE(v.ended());
  EXPECT_EQ(steps, 3);  // the start at t = 0 and two steps
  // Λ(2) = Λ(1)·½ + deposits: (0, 0) 4·½ + 2 = 4, (1, 0) 6, (3, 1) 8·½ = 4.
  EXPECT_NEAR(v.map().value(0, 0), 4.0, kTol);
  EXPECT_NEAR(v.map().value(1, 0), 6.0, kTol);
  EXPECT_NEAR(v.map().value(3, 1), 4.0, kTol);
  EXPECT_TRUE(v.objectives().empty());
  EXPECT_EQ(v.agents()[0].objectiveId, -1);

  // Radii of the agents' classes; positions at the centres of their last deltas' cells.
  EXPECT_DOUBLE_EQ(v.agents()[0].radius, 0.5);
  EXPECT_DOUBLE_EQ(v.agents()[1].radius, 0.75);
  EXPECT_FALSE(v.agents()[0].poseKnown);
  EXPECT_DOUBLE_EQ(v.agents()[0].position.x(), 0.25);
  EXPECT_DOUBLE_EQ(v.agents()[0].position.y(), 0.25);
  EXPECT_DOUBLE_EQ(v.agents()[1].position.x(), 0.75);  // cell (1, 0)
  EXPECT_DOUBLE_EQ(v.agents()[1].position.y(), 0.25);
  EXPECT_DOUBLE_EQ(v.agents()[1].power, 700.0);
  EXPECT_DOUBLE_EQ(v.agents()[1].u.y(), 0.2);

  const report::RunResult r = v.result(3, "variable");
  EXPECT_EQ(r.seed, 3u);
  EXPECT_EQ(r.power, "variable");
  ASSERT_EQ(r.samples.size(), 3u);
  // e = Σ (Λ* − Λ)²·h²; ê = sqrt(e / 2).
  // t = 0: 8·100·0.25 = 200, ê = 10.
  // t = 1: (6·100 + 6² + 2²)·0.25 = 160, ê = √80.
  // t = 2: (5·100 + 6² + 4² + 6²)·0.25 = 147, ê = √73.5.
  const double e0 = 10.0, e1 = std::sqrt(80.0), e2 = std::sqrt(73.5);
  EXPECT_DOUBLE_EQ(r.samples[0].time, 0.0);
  EXPECT_NEAR(r.samples[0].rmsError, e0, kTol);
  EXPECT_NEAR(r.samples[1].error, 160.0, 1e-9);
  EXPECT_NEAR(r.samples[1].rmsError, e1, kTol);
  EXPECT_NEAR(r.samples[2].error, 147.0, 1e-9);
  EXPECT_NEAR(r.samples[2].rmsError, e2, kTol);
  // ē, eq. (18), by the trapezoid: (e0 + e1)/2 after one time unit, then the mean of both.
  EXPECT_NEAR(r.samples[1].meanError, 0.5 * (e0 + e1), kTol);
  EXPECT_NEAR(r.samples[2].meanError, 0.5 * (0.5 * (e0 + e1) + 0.5 * (e1 + e2)), kTol);
  // Mean K over the team: (100 + 300)/2, then (500 + 700)/2.
  EXPECT_DOUBLE_EQ(r.samples[1].meanPower, 200.0);
  EXPECT_DOUBLE_EQ(r.samples[2].meanPower, 600.0);
  // Objectives counted over step 0 (tick 0's update) and step 1 (tick 1's: none).
  EXPECT_EQ(r.samples[1].objectives, 1);
  EXPECT_EQ(r.samples[2].objectives, 0);
  // Path: agent 0 min(5, 1) + 0.6, agent 1 0.5 + 0.2.
  ASSERT_EQ(r.pathLengths.size(), 2u);
  EXPECT_NEAR(r.pathLengths[0], 1.6, 1e-8);
  EXPECT_NEAR(r.pathLengths[1], 0.7, kTol);
  // Λ distribution every time unit; at t = 2 the cells are 0,0,0,0,0,4,4,6.
  ASSERT_EQ(r.distribution.size(), 3u);
  const BoxStats& b = r.distribution[2].box;
  EXPECT_DOUBLE_EQ(r.distribution[2].time, 2.0);
  EXPECT_NEAR(b.min, 0.0, kTol);
  EXPECT_NEAR(b.median, 0.0, kTol);
  EXPECT_NEAR(b.q3, 4.0, kTol);  // type 7: position 5.25 between 4 and 4
  EXPECT_NEAR(b.max, 6.0, kTol);
  EXPECT_NEAR(b.mean, 14.0 / 8.0, kTol);
}

// With cov-sim's ticks: a step waits for the tick that names its contributors, applies only
// their deposits and K, and the poses give the positions and the path (|v|·dt).
TEST(TeamView, FollowsTheContributorsAndPosesOfCovSimsTicks) {
  const Scenario sc = tinyScenario();
  TeamView v(sc, 1.0);
  v.onTick(tick(0, {pose(0, 0, 0.25, 0.25, 0, 0), pose(1, 0, 1.75, 0.75, 0, 0)}, {}));
  EXPECT_TRUE(v.synced());
  EXPECT_TRUE(v.simSeen());
  v.onCommand(command(0, 0, 100.0, 1.0, 0.0));
  v.onCommand(command(1, 0, 300.0, 0.0, -1.0));
  v.onDelta(delta(0, 0, 0, 0, 4.0));
  v.onDelta(delta(1, 0, 3, 1, 8.0));
  EXPECT_EQ(v.tick(), 0);  // both deltas are in, but tick 1 has not said whose count
  // Tick 1: only agent 1's deposit is in the true field.
  v.onTick(tick(1, {pose(0, 1, 0.5, 0.25, 0.25, 0.0), pose(1, 1, 1.75, 0.5, 0.0, -0.25)}, {1}));
  ASSERT_EQ(v.tick(), 1);
  EXPECT_NEAR(v.map().value(0, 0), 0.0, kTol);  // agent 0's deposit left out
  EXPECT_NEAR(v.map().value(3, 1), 8.0, kTol);
  EXPECT_TRUE(v.agents()[0].poseKnown);
  EXPECT_DOUBLE_EQ(v.agents()[0].position.x(), 0.5);
  EXPECT_DOUBLE_EQ(v.agents()[1].position.y(), 0.5);
  EXPECT_DOUBLE_EQ(v.agents()[0].power, 0.0);  // not a contributor: its command not counted
  EXPECT_DOUBLE_EQ(v.agents()[1].power, 300.0);

  const report::RunResult r = v.result(1, "500");
  ASSERT_EQ(r.samples.size(), 2u);
  // t = 1: (7·100 + 2²)·0.25 = 176, ê = √88; K = 300 / 2 agents.
  EXPECT_NEAR(r.samples[1].error, 176.0, 1e-9);
  EXPECT_NEAR(r.samples[1].rmsError, std::sqrt(88.0), kTol);
  EXPECT_DOUBLE_EQ(r.samples[1].meanPower, 150.0);
  // Path: |v|·dt of the poses of tick 1, 0.25 each.
  EXPECT_NEAR(r.pathLengths[0], 0.25, kTol);
  EXPECT_NEAR(r.pathLengths[1], 0.25, kTol);
}

}  // namespace
}  // namespace cov::analysis
