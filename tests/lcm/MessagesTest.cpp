// The message conversions of net/Messages: each model value goes through its message and LCM's
// encoding and comes back equal, field by field; a malformed message is refused by the
// receiver's check and counted by an Endpoint, never handed on. memq:// only.
#include <cov/net/Endpoint.h>
#include <cov/net/Messages.h>
#include <cov/net/ProcessNames.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace cov::net {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class Msg>
std::vector<std::uint8_t> encoded(Msg& m) {
  m.mission = "m";
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

/// The message as a receiver has it: encoded, then decoded into a fresh one.
template <class Msg>
Msg overTheWire(Msg m) {
  std::vector<std::uint8_t> buf = encoded(m);
  Msg out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}

/// Publishes `bad` from its sender on memq to an Endpoint that checks it with isValid(·,
/// limits): how many reached the handler, and what the Endpoint counted as invalid.
template <class Msg>
struct Receiver {
  int handled{0};
  void on(const Msg&) { ++handled; }
};
template <class Msg>
std::pair<int, std::int64_t> deliver(Msg bad, const MessageLimits& limits) {
  lcm::LCM lcm("memq://");
  Endpoint tx(lcm, "m", bad.sender, 10), rx(lcm, "m", "rx", 10);
  Receiver<Msg> r;
  rx.subscribe<Msg>("C", &Receiver<Msg>::on, &r,
                    [&limits](const Msg& m) { return isValid(m, limits); });
  tx.publish("C", bad);
  while (lcm.handleTimeout(0) > 0) {
  }
  return {r.handled, rx.counters().rejectedInvalid};
}

// 3 agents on a 20 × 10 grid, 1000 steps of 0.1, patches of at most 7 × 7 cells.
const MessageLimits kLimits{3, 20, 10, 1000, 0.1, 7};

TEST(Messages, ADepositRoundTripsThroughItsDelta) {
  CoveragePatch p;
  p.stamp = 1.3;  // t_13, the end of step 12
  p.cx0 = -1;     // a footprint may stick out of the grid
  p.cy0 = 4;
  p.width = 2;
  p.height = 3;
  p.increments = {0.5, 1.0, 0.0, 2.0, 0.125, 3.0};
  coverage_delta_t msg{};
  msg.prev_tick = -1;
  toMessage(p, 2, 12, msg);
  msg.sender = agentName(2);
  const coverage_delta_t got = overTheWire(msg);
  EXPECT_EQ(got.agent, 2);
  EXPECT_EQ(got.tick, 12);
  EXPECT_EQ(got.n, 6);
  EXPECT_TRUE(isValid(got, kLimits));
  CoveragePatch back;
  fromMessage(got, back);
  EXPECT_EQ(back.stamp, p.stamp);
  EXPECT_EQ(back.cx0, p.cx0);
  EXPECT_EQ(back.cy0, p.cy0);
  EXPECT_EQ(back.width, p.width);
  EXPECT_EQ(back.height, p.height);
  EXPECT_EQ(back.increments, p.increments);

  coverage_delta_t nan = msg;  // an increment that is not a number
  nan.increments[3] = kNaN;
  EXPECT_EQ(deliver(nan, kLimits), std::make_pair(0, std::int64_t{1}));
}

TEST(Messages, AnAgentsDecisionRoundTripsThroughItsCommand) {
  AgentDecision d;
  d.power = 812.5;
  d.motion.u = Vec2(-1.25, 2.5);
  d.motion.varsigma = 0.75;
  d.motion.wLoc = 0.9440875112949020;
  d.motion.wGlo = 1.0 - 0.9440875112949020;
  ObjectiveAssignment heading;
  heading.point = Vec2(30.5, -4.0);
  heading.objectiveId = 6;
  command_t msg{};
  toMessage(d, heading, 1, 42, 4.2, msg);
  msg.sender = agentName(1);
  msg.tick_utime = 0;
  const command_t got = overTheWire(msg);
  EXPECT_EQ(got.agent, 1);
  EXPECT_EQ(got.tick, 42);
  EXPECT_EQ(got.t, 4.2);
  ASSERT_TRUE(isValid(got, kLimits));
  AgentDecision back;
  back.footprint.cells = 9;  // a receiver's reused decision: what is not sent is reset
  fromMessage(got, back);
  EXPECT_EQ(back.power, d.power);
  EXPECT_EQ(back.motion.u.x(), d.motion.u.x());
  EXPECT_EQ(back.motion.u.y(), d.motion.u.y());
  EXPECT_EQ(back.motion.varsigma, d.motion.varsigma);
  EXPECT_EQ(back.motion.wLoc, d.motion.wLoc);
  EXPECT_EQ(back.motion.wGlo, d.motion.wGlo);
  EXPECT_EQ(back.footprint.cells, 0);
  const ObjectiveAssignment o = objectiveOf(got);
  EXPECT_EQ(o.objectiveId, 6);
  ASSERT_TRUE(o.point.has_value());
  EXPECT_EQ(o.point->x(), 30.5);
  EXPECT_EQ(o.point->y(), -4.0);
  toMessage(d, ObjectiveAssignment{}, 1, 43, 4.3, msg);  // no objective point: u_glo = 0
  EXPECT_FALSE(objectiveOf(overTheWire(msg)).point.has_value());

  command_t negative = got;  // a power below 0
  negative.power = -1.0;
  EXPECT_FALSE(isValid(negative, kLimits));
  command_t nanWeight = got;
  nanWeight.w_loc = kNaN;
  EXPECT_FALSE(isValid(nanWeight, kLimits));
  command_t stranger = got;  // agent 3 of a team of 3
  stranger.agent = 3;
  EXPECT_FALSE(isValid(stranger, kLimits));
  EXPECT_EQ(deliver(nanWeight, kLimits), std::make_pair(0, std::int64_t{1}));
}

TEST(Messages, AnObjectivesUpdateRoundTripsAssignmentsAndObjectives) {
  std::vector<ObjectiveAssignment> assignments(3);
  assignments[0].point = Vec2(12.5, -3.25);
  assignments[0].objectiveId = 7;
  assignments[1].objectiveId = -1;  // no point at all
  assignments[2].point = Vec2(0.0, 99.0);
  assignments[2].objectiveId = -1;  // a point that stands for no objective
  std::vector<Objective> objectives(2);
  objectives[0].id = 7;
  objectives[0].position = Vec2(12.5, -3.25);
  objectives[0].cells = 41;
  objectives[0].error = 1234.5;
  objectives[0].born = 3.0;
  objectives[1].id = 9;
  objectives[1].position = Vec2(40.0, 60.5);
  objectives[1].cells = 1;
  objectives[1].error = 0.25;
  objectives[1].born = 2.5;
  objectives_t msg{};
  toMessage(assignments, objectives, 30, 3.0, msg);
  msg.sender = kCoordinatorName;
  const objectives_t got = overTheWire(msg);
  EXPECT_EQ(got.tick, 30);
  EXPECT_EQ(got.t, 3.0);
  EXPECT_EQ(got.n_agents, 3);
  ASSERT_TRUE(isValid(got, kLimits));
  for (int i = 0; i < 3; ++i) {
    const ObjectiveAssignment a = assignmentOf(got, i);
    const ObjectiveAssignment& want = assignments[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.objectiveId, want.objectiveId) << i;
    ASSERT_EQ(a.point.has_value(), want.point.has_value()) << i;
    if (want.point) {
      EXPECT_EQ(a.point->x(), want.point->x()) << i;
      EXPECT_EQ(a.point->y(), want.point->y()) << i;
    }
  }
  std::vector<Objective> back(5);  // a receiver's buffer from a larger update
  fromMessage(got, back);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_EQ(back[j].id, objectives[j].id) << j;
    EXPECT_EQ(back[j].position.x(), objectives[j].position.x()) << j;
    EXPECT_EQ(back[j].position.y(), objectives[j].position.y()) << j;
    EXPECT_EQ(back[j].cells, objectives[j].cells) << j;
    EXPECT_EQ(back[j].error, objectives[j].error) << j;
    EXPECT_EQ(back[j].born, objectives[j].born) << j;
  }

  objectives_t negative = msg;  // a blob of -1 cells
  negative.blob_cells[1] = -1;
  EXPECT_FALSE(isValid(negative, kLimits));
  objectives_t badId = msg;  // ids below -1 stand for nothing
  badId.objective_id[1] = -2;
  EXPECT_FALSE(isValid(badId, kLimits));
  objectives_t nanPoint = msg;
  nanPoint.point_y[0] = kNaN;
  EXPECT_FALSE(isValid(nanPoint, kLimits));
  objectives_t nanError = msg;
  nanError.blob_error[0] = kNaN;
  EXPECT_FALSE(isValid(nanError, kLimits));
  EXPECT_EQ(deliver(negative, kLimits), std::make_pair(0, std::int64_t{1}));
}

TEST(Messages, AMetricsSampleRoundTripsWithAndWithoutItsDistribution) {
  MetricsSample s;
  s.time = 12.5;
  s.error = 4.5e6;
  s.rmsError = 21.25;
  s.meanError = 30.5;
  s.meanPower = 812.75;
  s.objectives = 5;
  const BoxStats box{0.0, 10.5, 25.0, 40.25, 80.0, 26.125};
  metrics_t msg{};
  msg.tick = 125;
  msg.total_ticks = 1000;
  msg.n_agents = 3;
  msg.path_length = {1.0, 2.0, 3.0};
  msg.present = {true, true, false};
  msg.sender = kSimName;
  toMessage(s, box, msg);
  const metrics_t got = overTheWire(msg);
  ASSERT_TRUE(isValid(got, kLimits));
  MetricsSample back;
  fromMessage(got, back);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.error, s.error);
  EXPECT_EQ(back.rmsError, s.rmsError);
  EXPECT_EQ(back.meanError, s.meanError);
  EXPECT_EQ(back.meanPower, s.meanPower);
  EXPECT_EQ(back.objectives, s.objectives);
  const std::optional<BoxStats> b = distributionOf(got);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->min, box.min);
  EXPECT_EQ(b->q1, box.q1);
  EXPECT_EQ(b->median, box.median);
  EXPECT_EQ(b->q3, box.q3);
  EXPECT_EQ(b->max, box.max);
  EXPECT_EQ(b->mean, box.mean);

  // Without a distribution the message says so, and carries none of the previous one.
  toMessage(s, std::nullopt, msg);
  const metrics_t bare = overTheWire(msg);
  EXPECT_FALSE(distributionOf(bare).has_value());
  EXPECT_EQ(bare.lambda_median, 0.0);

  metrics_t nanQuartile = got;  // a distribution with a quartile that is not a number
  nanQuartile.lambda_q3 = kNaN;
  EXPECT_FALSE(isValid(nanQuartile, kLimits));
  metrics_t nanPower = got;
  nanPower.mean_power = kNaN;
  EXPECT_FALSE(isValid(nanPower, kLimits));
  metrics_t fewer = got;  // -1 live objectives
  fewer.objectives = -1;
  EXPECT_FALSE(isValid(fewer, kLimits));
  EXPECT_EQ(deliver(nanQuartile, kLimits), std::make_pair(0, std::int64_t{1}));
}

template <class Msg>
bool fits(Msg& m) {
  std::vector<std::uint8_t> buf = encoded(m);
  const bool whole = arraysFit(&m, buf.data(), static_cast<int>(buf.size()));
  const bool cut = arraysFit(&m, buf.data(), static_cast<int>(buf.size()) - 1);
  return whole && !cut;
}

// The pre-decode walk must follow the .lcm definitions: every valid encoding passes it, and
// one byte short fails it (so a change of a message without the walk's change is caught).
/// A tile of a keyframe of a 20 × 10 grid, 3 agents: the top right 5 × 2 cells.
map_tile_t cornerTile() {
  map_tile_t m;
  m.sender = kCoordinatorName;
  m.keyframe = 10 * 256;  // keyframeNumber(10, 0)
  m.tick = 10;
  m.t = 1.0;
  m.tile_index = 0;
  m.tile_count = 4;
  m.cx0 = 15;
  m.cy0 = 8;
  m.width = 5;
  m.height = 2;
  m.n = 10;
  m.values.assign(10, 1.0);
  m.n_agents = 3;
  m.applied_tick = {9, 9, 9};
  m.poses.resize(3);
  for (int i = 0; i < 3; ++i) {
    m.poses[static_cast<std::size_t>(i)].agent = i;
    m.poses[static_cast<std::size_t>(i)].path_length = 2.5;
  }
  return m;
}

TEST(Messages, AMapTileMustLieInsideTheGridWhateverItsNumbers) {
  EXPECT_TRUE(isValid(cornerTile(), kLimits));
  EXPECT_EQ(deliver(cornerTile(), kLimits), (std::pair<int, std::int64_t>{1, 0}));
  const int kMax = std::numeric_limits<std::int32_t>::max();
  map_tile_t m = cornerTile();
  m.cx0 = 16;  // one column past the edge
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.cy0 = 9;  // one row past the edge
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.cx0 = kMax - 2;  // cx0 + width wraps to a negative int: must not pass as "inside"
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.cy0 = kMax;
  m.height = kMax;
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.width = m.n = kMax;  // a width·height of 2·kMax cells, n matching only in 32 bits
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.tile_count = 201;  // more tiles than the 200 cells
  EXPECT_FALSE(isValid(m, kLimits));
  m.tile_count = 200;
  EXPECT_TRUE(isValid(m, kLimits));
  m = cornerTile();
  m.cx0 = kMax - 2;
  EXPECT_EQ(deliver(m, kLimits), (std::pair<int, std::int64_t>{0, 1}));  // dropped and counted
  // The poses it carries (a resumed cov-sim takes them): agent i at index i, finite, a path
  // length >= 0.
  m = cornerTile();
  m.poses[1].agent = 2;
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.poses[2].path_length = -1.0;
  EXPECT_FALSE(isValid(m, kLimits));
  m = cornerTile();
  m.poses[0].path_length = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isValid(m, kLimits));
}

TEST(Messages, ArraysFitFollowsEveryMessageLayout) {
  tick_t t;
  t.n_agents = 2;
  t.poses.resize(2);
  for (auto& p : t.poses) p.mission = "mission", p.sender = "cov-sim";
  t.n_contributors = 1;
  t.contributors = {1};
  EXPECT_TRUE(fits(t));
  coverage_delta_t d;
  d.n = 3;
  d.increments = {1, 2, 3};
  EXPECT_TRUE(fits(d));
  objectives_t o;
  o.n_agents = 2;
  o.objective_id = {1, 2};
  o.has_point = {true, false};
  o.point_x = o.point_y = {0, 1};
  o.n_blobs = 1;
  o.blob_id = {3};
  o.blob_x = o.blob_y = o.blob_error = o.blob_born = {1.0};
  o.blob_cells = {4};
  EXPECT_TRUE(fits(o));
  map_tile_t tile;
  tile.n = 2;
  tile.values = {1, 2};
  tile.n_agents = 1;
  tile.applied_tick = {5};
  tile.poses.resize(1);
  tile.poses[0].sender = "cov-sim";
  EXPECT_TRUE(fits(tile));
  metrics_t m;
  m.power = "variable";
  m.n_agents = 2;
  m.path_length = {1, 2};
  m.present = {true, true};
  EXPECT_TRUE(fits(m));
  repair_t r;
  r.kind = repair_t::DELTA;
  r.n = 2;
  r.ticks = {4, 7};
  EXPECT_TRUE(fits(r));
  command_t c;
  EXPECT_TRUE(fits(c));
  pose_t p;
  p.mission = "mission";
  p.sender = "cov-robot-1";
  EXPECT_TRUE(fits(p));
  status_t st;
  st.process = "cov-sim";
  EXPECT_TRUE(fits(st));
}

// A string's length counts its NUL, so it is at least 1; LCM's decode copies length - 1
// bytes, 2^31 - 1 of them for a length of -2^31 (cov-fuzz found it: a status_t or command_t
// with that mission length crashed the receiver). The mission's length is the int32 after
// the fingerprint and utime.
template <class Msg>
void refusesImpossibleMissionLengths(Msg m) {
  std::vector<std::uint8_t> buf = encoded(m);
  for (std::uint32_t length : {0x80000000u, 0xffffffffu, 0u}) {
    for (int i = 0; i < 4; ++i)
      buf[16 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (24 - 8 * i));
    EXPECT_FALSE(arraysFit(&m, buf.data(), static_cast<int>(buf.size()))) << length;
    lcm::LCM lcm("memq://");
    Endpoint rx(lcm, "m", "rx", 10);
    Receiver<Msg> r;
    rx.subscribe<Msg>("C", &Receiver<Msg>::on, &r);
    lcm.publish("C", buf.data(), static_cast<unsigned int>(buf.size()));
    while (lcm.handleTimeout(0) > 0) {
    }
    EXPECT_EQ(r.handled, 0);
    EXPECT_EQ(rx.counters().rejectedDecode, 1);
  }
}

TEST(Messages, AStringLengthBelowOneIsRefusedBeforeDecoding) {
  refusesImpossibleMissionLengths(tick_t{});
  refusesImpossibleMissionLengths(command_t{});
  refusesImpossibleMissionLengths(coverage_delta_t{});
  refusesImpossibleMissionLengths(objectives_t{});
  refusesImpossibleMissionLengths(map_tile_t{});
  refusesImpossibleMissionLengths(metrics_t{});
  refusesImpossibleMissionLengths(status_t{});
  refusesImpossibleMissionLengths(repair_t{});
}

/// Agent 2's deltas of steps 4 and 7, asked for again.
repair_t deltaRepair() {
  repair_t m;
  m.sender = kCoordinatorName;
  m.kind = repair_t::DELTA;
  m.agent = 2;
  m.n = 2;
  m.ticks = {4, 7};
  return m;
}

TEST(Messages, ARepairRequestNamesAnAgentOnlyWhereItsKindHasOne) {
  EXPECT_TRUE(isValid(deltaRepair(), kLimits));
  EXPECT_EQ(deliver(deltaRepair(), kLimits), (std::pair<int, std::int64_t>{1, 0}));
  repair_t m = deltaRepair();
  m.agent = 3;  // the team is agents 0..2
  EXPECT_FALSE(isValid(m, kLimits));
  m.agent = -1;  // a delta is always some agent's
  EXPECT_FALSE(isValid(m, kLimits));
  m = deltaRepair();
  m.kind = repair_t::TICK;  // a tick is cov-sim's, not an agent's
  EXPECT_FALSE(isValid(m, kLimits));
  m.agent = -1;
  EXPECT_TRUE(isValid(m, kLimits));
  m = deltaRepair();
  m.ticks[1] = -1;
  EXPECT_FALSE(isValid(m, kLimits));
  m = deltaRepair();
  m.kind = repair_t::KEYFRAME;  // a keyframe names no tick
  EXPECT_FALSE(isValid(m, kLimits));
  m.n = 0;
  m.ticks.clear();
  EXPECT_TRUE(isValid(m, kLimits));  // agent 2's map
  m.agent = -1;
  EXPECT_TRUE(isValid(m, kLimits));  // the coordinator's
  m.kind = repair_t::KEYFRAME + 1;
  EXPECT_FALSE(isValid(m, kLimits));
  m = deltaRepair();
  m.n = kMaxRepairTicks + 1;
  m.ticks.assign(static_cast<std::size_t>(m.n), 1);
  EXPECT_FALSE(isValid(m, kLimits));
  m = deltaRepair();
  m.agent = 7;
  EXPECT_EQ(deliver(m, kLimits), (std::pair<int, std::int64_t>{0, 1}));  // dropped and counted
}

// The receiver's own scenario bounds every tick and time: 1000 steps of 0.1 (kLimits).
TEST(Messages, TicksAndTimesLieInTheReceiversMissionWithTheirTimesTheirTicksTimesDt) {
  tick_t t{};
  t.sender = kSimName;
  t.tick = 1000;  // the last tick
  t.t = 100.0;
  t.total_ticks = 1000;
  t.n_agents = 3;
  for (int i = 0; i < 3; ++i) {
    pose_t p{};
    p.agent = i;
    p.tick = t.tick;
    p.t = t.t;
    t.poses.push_back(p);
  }
  EXPECT_TRUE(isValid(t, kLimits));
  tick_t m = t;
  m.tick = std::int64_t{1} << 62;  // the forged tick that made the replicas spin
  m.t = static_cast<double>(m.tick) * 0.1;
  for (auto& p : m.poses) p.tick = m.tick, p.t = m.t;
  EXPECT_FALSE(isValid(m, kLimits));
  m = t;
  m.total_ticks = 10;  // the end is the receiver's scenario's, not the message's
  m.tick = 10;
  m.t = 1.0;
  for (auto& p : m.poses) p.tick = m.tick, p.t = m.t;
  EXPECT_FALSE(isValid(m, kLimits));
  m = t;
  m.t = 100.001;  // t_1000 = 100: a thousandth off is not rounding
  for (auto& p : m.poses) p.t = m.t;
  EXPECT_FALSE(isValid(m, kLimits));
  m = t;
  m.t = std::nextafter(100.0, 200.0);  // one ulp off is
  for (auto& p : m.poses) p.t = m.t;
  EXPECT_TRUE(isValid(m, kLimits));
  m = t;
  m.poses[1].tick = 999;  // a pose of another tick at this tick's time
  EXPECT_FALSE(isValid(m, kLimits));
  m.poses[1].t = 99.9;  // of an older tick with its time: a stale measured pose
  EXPECT_TRUE(isValid(m, kLimits));
  m = t;
  m.tick = 999;
  m.t = 99.9;
  for (auto& p : m.poses) p.tick = m.tick, p.t = m.t;
  m.poses[2].tick = 1000;  // of a later tick
  m.poses[2].t = 100.0;
  EXPECT_FALSE(isValid(m, kLimits));
  m = t;
  m.sender = kCoordinatorName;  // ticks are cov-sim's
  EXPECT_FALSE(isValid(m, kLimits));

  // A delta's stamp is the end of its step, (tick + 1)·dt; the last tick has no step.
  coverage_delta_t d{};
  d.prev_tick = -1;
  d.sender = agentName(1);
  d.agent = 1;
  d.tick = 999;
  d.stamp = 100.0;
  d.width = d.height = 1;
  d.n = 1;
  d.increments = {1.0};
  EXPECT_TRUE(isValid(d, kLimits));
  coverage_delta_t e = d;
  e.stamp = 99.9;  // the start of its step
  EXPECT_FALSE(isValid(e, kLimits));
  e = d;
  e.tick = 1000;
  e.stamp = 100.1;
  EXPECT_FALSE(isValid(e, kLimits));

  command_t c{};
  c.sender = agentName(0);
  c.tick = 5;
  c.t = 0.5;
  EXPECT_TRUE(isValid(c, kLimits));
  c.t = 1.1e11;
  EXPECT_FALSE(isValid(c, kLimits));

  // A keyframe 10⁶ at t ≈ 1.1·10¹¹ (the forged tile an agent synced from).
  map_tile_t k = cornerTile();
  k.keyframe = 1000000;
  EXPECT_FALSE(isValid(k, kLimits));  // a keyframe's number is its tick's: tick·256 + n, n < 256
  k.keyframe = 11 * 256;
  EXPECT_FALSE(isValid(k, kLimits));
  k.keyframe = 10 * 256 + 255;  // the last number of tick 10
  EXPECT_TRUE(isValid(k, kLimits));
  k = cornerTile();
  k.t = 109951162777.6;
  EXPECT_FALSE(isValid(k, kLimits));
  k = cornerTile();
  k.applied_tick[2] = 10;  // a map at tick 10 holds steps up to 9
  EXPECT_FALSE(isValid(k, kLimits));

  metrics_t x{};
  x.sender = kSimName;
  x.tick = 3;
  x.t = 0.3;
  x.total_ticks = 1000;
  x.n_agents = 3;
  x.path_length = {0.0, 1.0, 2.0};
  x.present = {true, true, true};
  EXPECT_TRUE(isValid(x, kLimits));
  x.path_length[1] = -1.0;
  EXPECT_FALSE(isValid(x, kLimits));
  x.path_length[1] = 1.0;
  x.tick = 1001;
  x.t = 100.1;
  EXPECT_FALSE(isValid(x, kLimits));

  objectives_t o{};
  o.sender = kCoordinatorName;
  o.tick = 20;
  o.t = 2.0;
  o.n_agents = 3;
  o.objective_id = {-1, -1, -1};
  o.has_point = {false, false, false};
  o.point_x = o.point_y = {0.0, 0.0, 0.0};
  o.n_blobs = 1;
  o.blob_id = {1};
  o.blob_x = o.blob_y = o.blob_error = {1.0};
  o.blob_cells = {1};
  o.blob_born = {2.0};
  EXPECT_TRUE(isValid(o, kLimits));
  o.blob_born = {40.0};  // born after the update that names it
  EXPECT_FALSE(isValid(o, kLimits));
}

// Each message from the roles that publish it (net/ProcessNames.h); a name outside the team is
// nobody's.
TEST(Messages, EachMessageComesFromTheRolesThatPublishIt) {
  EXPECT_EQ(agentOf("cov-agent-2", 3), 2);
  EXPECT_EQ(agentOf("cov-agent-3", 3), -1);   // the team is 0..2
  EXPECT_EQ(agentOf("cov-agent-02", 3), -1);  // one spelling per agent
  EXPECT_EQ(agentOf("cov-agent-", 3), -1);
  EXPECT_EQ(agentOf("cov-agent-1x", 3), -1);
  EXPECT_EQ(agentOf("cov-agent-99999999999", 3), -1);
  EXPECT_EQ(agentOf("cov-sim", 3), -1);

  EXPECT_EQ(robotOf("cov-robot-2", 3), 2);
  EXPECT_EQ(robotOf("cov-robot-02", 3), -1);
  EXPECT_EQ(robotOf("cov-agent-2", 3), -1);
  EXPECT_EQ(robotOf(robotName(1), 3), 1);

  // A measured pose from robot i's localisation only, of a tick of the mission or -1 (t 0).
  pose_t p{};
  p.sender = robotName(2);
  p.agent = 2;
  p.tick = -1;
  EXPECT_TRUE(isValid(p, kLimits));
  p.tick = 1000;
  p.t = 100.0;
  EXPECT_TRUE(isValid(p, kLimits));
  pose_t q = p;
  q.agent = 1;  // robot 2's localisation giving robot 1's pose
  EXPECT_FALSE(isValid(q, kLimits));
  q = p;
  q.sender = agentName(2);  // the agent is not its localisation
  EXPECT_FALSE(isValid(q, kLimits));
  q = p;
  q.tick = 1001;  // past the mission's end
  q.t = 100.1;
  EXPECT_FALSE(isValid(q, kLimits));
  q = p;
  q.tick = -1;  // no tick, with a time
  EXPECT_FALSE(isValid(q, kLimits));
  for (double pose_t::*f :
       {&pose_t::x, &pose_t::y, &pose_t::vx, &pose_t::vy, &pose_t::theta, &pose_t::path_length}) {
    q = p;
    q.*f = std::nan("");
    EXPECT_FALSE(isValid(q, kLimits));
    q.*f = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(isValid(q, kLimits));
  }
  q = p;
  q.path_length = -1.0;
  EXPECT_FALSE(isValid(q, kLimits));

  command_t c{};
  c.sender = agentName(0);
  c.agent = 1;  // agent 0 commanding agent 1's robot
  c.tick = 5;
  c.t = 0.5;
  EXPECT_FALSE(isValid(c, kLimits));
  c.sender = agentName(1);
  EXPECT_TRUE(isValid(c, kLimits));

  coverage_delta_t d{};

  d.prev_tick = -1;
  d.agent = 2;
  d.tick = 4;
  d.stamp = 0.5;
  d.sender = agentName(1);  // agent 1 depositing for agent 2
  EXPECT_FALSE(isValid(d, kLimits));
  d.sender = kCoordinatorName;  // a holder's answer to a repair
  EXPECT_TRUE(isValid(d, kLimits));
  d.sender = kSimName;
  EXPECT_FALSE(isValid(d, kLimits));

  map_tile_t k = cornerTile();
  k.sender = agentName(2);  // an agent's map, asked for by a repair
  EXPECT_TRUE(isValid(k, kLimits));
  k.sender = kSimName;
  EXPECT_FALSE(isValid(k, kLimits));

  status_t st{};

  st.last_delta = -1;
  st.sender = kSimName;
  st.process = kSimName;
  st.agent = -1;
  st.state = status_t::DONE;
  st.tick = 1000;
  EXPECT_TRUE(isValid(st, kLimits));
  st.sender = agentName(0);  // an agent saying it is cov-sim
  EXPECT_FALSE(isValid(st, kLimits));
  st.process = kAgentProcess;
  EXPECT_FALSE(isValid(st, kLimits));  // with agent -1
  st.agent = 0;
  EXPECT_TRUE(isValid(st, kLimits));
  st.agent = 1;  // agent 0 speaking for agent 1
  EXPECT_FALSE(isValid(st, kLimits));
  st.sender = "cov-intruder";
  st.process = "cov-intruder";
  st.agent = -1;
  EXPECT_FALSE(isValid(st, kLimits));
  st.sender = st.process = kLaunchName;
  EXPECT_TRUE(isValid(st, kLimits));

  repair_t r = deltaRepair();
  r.sender = kLaunchName;
  EXPECT_TRUE(isValid(r, kLimits));
  r.sender = "cov-agent-7";
  EXPECT_FALSE(isValid(r, kLimits));
}

// A delta's rectangle meets the grid (sums in 64 bits), its sides within the widest footprint.
TEST(Messages, ADeltaMeetsTheGridWithSidesOfAFootprint) {
  coverage_delta_t d{};
  d.prev_tick = -1;
  d.sender = agentName(0);
  d.agent = 0;
  d.tick = 0;
  d.stamp = 0.1;
  d.cx0 = -6;  // columns -6..0: the last one on the grid
  d.cy0 = 9;   // row 9, the top one
  d.width = 7;
  d.height = 1;
  d.n = 7;
  d.increments.assign(7, 1.0);
  EXPECT_TRUE(isValid(d, kLimits));
  d.cx0 = -7;  // columns -7..-1: off the grid
  EXPECT_FALSE(isValid(d, kLimits));
  d.cx0 = 20;
  EXPECT_FALSE(isValid(d, kLimits));
  d.cx0 = std::numeric_limits<std::int32_t>::min();  // cx0 + width must not wrap
  EXPECT_FALSE(isValid(d, kLimits));
  d.cx0 = 0;
  d.cy0 = 10;
  EXPECT_FALSE(isValid(d, kLimits));
  d.cy0 = 0;
  d.width = 8;  // wider than a footprint of this scenario
  d.n = 8;
  d.increments.assign(8, 1.0);
  EXPECT_FALSE(isValid(d, kLimits));
  d.width = d.height = d.n = 0;  // a footprint off the grid deposits nothing
  d.increments.clear();
  d.cx0 = 5000;
  EXPECT_TRUE(isValid(d, kLimits));

  // The limits of a scenario: R = 2 on unit cells spans at most 6 cells (⌈4⌉ + 2).
  Scenario sc;
  sc.geometry.xMax = 20;
  sc.geometry.yMax = 10;
  sc.duration = 3.0;
  AgentClass robot;
  robot.motion.radius = 2.0;
  robot.count = 2;
  robot.starts = {Vec2(1, 1), Vec2(2, 2)};
  sc.classes.push_back(robot);
  const MessageLimits l = messageLimits(sc, *sc.buildDomain());
  EXPECT_EQ(l.agents, 2);
  EXPECT_EQ(l.sizeX, 20);
  EXPECT_EQ(l.sizeY, 10);
  EXPECT_EQ(l.totalTicks, 30);
  EXPECT_EQ(l.dt, 0.1);
  EXPECT_EQ(l.maxPatchSide, 6);
}

}  // namespace
}  // namespace cov::net
