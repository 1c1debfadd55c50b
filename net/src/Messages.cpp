#include <cov/net/KeyframeAssembly.h>
#include <cov/net/Messages.h>
#include <cov/net/ProcessNames.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cov::net {

void toMessage(const CoveragePatch& patch, int agent, std::int64_t tick, coverage_delta_t& out,
               std::int64_t prevTick) {
  out.agent = agent;
  out.tick = tick;
  out.prev_tick = prevTick;
  out.stamp = patch.stamp;
  out.cx0 = patch.cx0;
  out.cy0 = patch.cy0;
  out.width = patch.width;
  out.height = patch.height;
  out.n = static_cast<std::int32_t>(patch.increments.size());
  out.increments = patch.increments;
}

void fromMessage(const coverage_delta_t& msg, CoveragePatch& out) {
  out.stamp = msg.stamp;
  out.cx0 = msg.cx0;
  out.cy0 = msg.cy0;
  out.width = msg.width;
  out.height = msg.height;
  out.increments = msg.increments;
}

void toMessage(const AgentDecision& decision, const ObjectiveAssignment& objective, int agent,
               std::int64_t tick, double t, command_t& out) {
  out.agent = agent;
  out.tick = tick;
  out.t = t;
  out.ux = decision.motion.u.x();
  out.uy = decision.motion.u.y();
  out.v = decision.base.v;
  out.omega = decision.base.omega;
  out.power = decision.power;
  out.varsigma = decision.motion.varsigma;
  out.w_loc = decision.motion.wLoc;
  out.w_glo = decision.motion.wGlo;
  out.objective_id = objective.objectiveId;
  out.has_objective = objective.point.has_value();
  out.objective_x = objective.point ? objective.point->x() : 0.0;
  out.objective_y = objective.point ? objective.point->y() : 0.0;
  out.avoiding = decision.motion.avoiding;
}

void fromMessage(const command_t& msg, AgentDecision& out) {
  out = AgentDecision();
  out.power = msg.power;
  out.motion.u = Vec2(msg.ux, msg.uy);
  out.base = BaseCommand{msg.v, msg.omega};
  out.motion.varsigma = msg.varsigma;
  out.motion.wLoc = msg.w_loc;
  out.motion.wGlo = msg.w_glo;
  out.motion.avoiding = msg.avoiding;
}

Pose poseOf(const pose_t& msg) { return Pose{Vec2(msg.x, msg.y), msg.theta}; }

void controlledPoints(const tick_t& m, const std::vector<Kinematics>& kinematics,
                      std::vector<Vec2>& out) {
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = kinematics[i].controlledPoint(poseOf(m.poses[i]));
}

ObjectiveAssignment objectiveOf(const command_t& msg) {
  ObjectiveAssignment a;
  a.objectiveId = msg.objective_id;
  if (msg.has_objective) a.point = Vec2(msg.objective_x, msg.objective_y);
  return a;
}

namespace {
/// The arrays of a message that share one count.
template <class... Arrays>
void resizeAll(std::size_t n, Arrays&... arrays) {
  (arrays.resize(n), ...);
}
}  // namespace

void toMessage(const std::vector<ObjectiveAssignment>& assignments,
               const std::vector<Objective>& objectives, std::int64_t tick, double t,
               objectives_t& out) {
  out.tick = tick;
  out.t = t;
  const std::size_t n = assignments.size();
  out.n_agents = static_cast<std::int32_t>(n);
  resizeAll(n, out.objective_id, out.has_point, out.point_x, out.point_y);
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectiveAssignment& a = assignments[i];
    out.objective_id[i] = a.objectiveId;
    out.has_point[i] = a.point.has_value();
    out.point_x[i] = a.point ? a.point->x() : 0.0;
    out.point_y[i] = a.point ? a.point->y() : 0.0;
  }
  const std::size_t b = objectives.size();
  out.n_blobs = static_cast<std::int32_t>(b);
  resizeAll(b, out.blob_id, out.blob_x, out.blob_y, out.blob_cells, out.blob_error, out.blob_born);
  for (std::size_t j = 0; j < b; ++j) {
    const Objective& o = objectives[j];
    out.blob_id[j] = o.id;
    out.blob_x[j] = o.position.x();
    out.blob_y[j] = o.position.y();
    out.blob_cells[j] = static_cast<std::int32_t>(o.cells);
    out.blob_error[j] = o.error;
    out.blob_born[j] = o.born;
  }
}

ObjectiveAssignment assignmentOf(const objectives_t& msg, int agent) {
  const auto i = static_cast<std::size_t>(agent);
  ObjectiveAssignment a;
  a.objectiveId = msg.objective_id[i];
  if (msg.has_point[i]) a.point = Vec2(msg.point_x[i], msg.point_y[i]);
  return a;
}

void fromMessage(const objectives_t& msg, std::vector<Objective>& out) {
  out.resize(static_cast<std::size_t>(msg.n_blobs));
  for (std::size_t j = 0; j < out.size(); ++j) {
    Objective& o = out[j];
    o = Objective();
    o.id = msg.blob_id[j];
    o.position = Vec2(msg.blob_x[j], msg.blob_y[j]);
    o.cells = static_cast<std::size_t>(msg.blob_cells[j]);
    o.error = msg.blob_error[j];
    o.born = msg.blob_born[j];
  }
}

void toMessage(const MetricsSample& sample, const std::optional<BoxStats>& distribution,
               metrics_t& out) {
  out.t = sample.time;
  out.error = sample.error;
  out.rms_error = sample.rmsError;
  out.mean_error = sample.meanError;
  out.mean_power = sample.meanPower;
  out.objectives = sample.objectives;
  out.has_distribution = distribution.has_value();
  const BoxStats b = distribution.value_or(BoxStats{});
  out.lambda_min = b.min;
  out.lambda_q1 = b.q1;
  out.lambda_median = b.median;
  out.lambda_q3 = b.q3;
  out.lambda_max = b.max;
  out.lambda_mean = b.mean;
}

void fromMessage(const metrics_t& msg, MetricsSample& out) {
  out.time = msg.t;
  out.error = msg.error;
  out.rmsError = msg.rms_error;
  out.meanError = msg.mean_error;
  out.meanPower = msg.mean_power;
  out.objectives = msg.objectives;
}

std::optional<BoxStats> distributionOf(const metrics_t& msg) {
  if (!msg.has_distribution) return std::nullopt;
  return BoxStats{msg.lambda_min, msg.lambda_q1,  msg.lambda_median,
                  msg.lambda_q3,  msg.lambda_max, msg.lambda_mean};
}

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
bool finite(double x) { return std::isfinite(x); }
bool agentOk(int a, const MessageLimits& l) { return a >= 0 && a < l.agents; }
template <class V>
bool allFinite(const V& v) {
  for (double x : v)
    if (!finite(x)) return false;
  return true;
}
}  // namespace

namespace {

// Walks an LCM encoding (big-endian; a string is an int32 length, NUL included, then bytes).
class Reader {
 public:
  Reader(const void* data, int size)
      : p_(static_cast<const std::uint8_t*>(data)), left_(size < 0 ? 0 : size) {}
  bool ok() const { return ok_; }
  void skip(std::int64_t n) {
    if (!ok_ || n < 0 || n > left_) {
      ok_ = false;
      return;
    }
    p_ += n;
    left_ -= n;
  }
  std::int32_t i32() {
    if (!ok_ || left_ < 4) {
      ok_ = false;
      return 0;
    }
    const std::uint32_t v = (std::uint32_t{p_[0]} << 24) | (std::uint32_t{p_[1]} << 16) |
                            (std::uint32_t{p_[2]} << 8) | std::uint32_t{p_[3]};
    skip(4);
    return static_cast<std::int32_t>(v);
  }
  // A string's length counts its NUL: below 1 it is no string (LCM's decode would copy
  // length - 1 bytes: 2^31 - 1 of them for a length of -2^31).
  void str() {
    const std::int32_t n = i32();
    if (n < 1) ok_ = false;
    skip(n);
  }
  /// `count` elements of `bytes` each.
  void array(std::int32_t count, int bytes) {
    if (count < 0) ok_ = false;
    skip(static_cast<std::int64_t>(count) * bytes);
  }
  /// Only a count that could fit at all (each element at least `minBytes`).
  bool plausible(std::int32_t count, int minBytes) {
    if (count < 0 || static_cast<std::int64_t>(count) * minBytes > left_) ok_ = false;
    return ok_;
  }
  // utime, mission, sender, seq, boot
  void header() {
    skip(8);
    str();
    str();
    skip(8 + 8);
  }

 private:
  const std::uint8_t* p_;
  std::int64_t left_;
  bool ok_{true};
};

// A pose_t's fields after its header: agent, tick, t, x, y, vx, vy, theta, path_length,
// present.
constexpr int kPoseFields = 4 + 8 + 8 + 40 + 8 + 1;

// `n` pose_t structs (nested: no fingerprint of their own).
void poses(Reader& r, std::int32_t n) {
  // header (utime, two string lengths, seq, boot), then the fields
  if (!r.plausible(n, 8 + 4 + 4 + 8 + 8 + kPoseFields)) return;
  for (std::int32_t i = 0; i < n && r.ok(); ++i) {
    r.header();
    r.skip(kPoseFields);
  }
}

}  // namespace

bool arraysFit(const tick_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);  // fingerprint
  r.header();
  r.skip(8 + 8 + 8);  // tick, t, total_ticks
  poses(r, r.i32());
  r.array(r.i32(), 4);
  return r.ok();
}

bool arraysFit(const pose_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(kPoseFields);
  return r.ok();
}

bool arraysFit(const command_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  // agent, tick, t, u, v, ω..w_glo, objective, tick_utime, avoiding
  r.skip(4 + 8 + 8 + 64 + 4 + 1 + 16 + 8 + 1);
  return r.ok();
}

bool arraysFit(const status_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.str();                     // process
  r.skip(4 + 1 + 8 + 8 + 48);  // agent, state, tick, last_delta, the counters
  return r.ok();
}

bool arraysFit(const coverage_delta_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(4 + 8 + 8 + 8 + 16);  // agent, tick, prev_tick, stamp, cx0, cy0, width, height
  r.array(r.i32(), 8);
  return r.ok();
}

bool arraysFit(const objectives_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(8 + 8);
  const std::int32_t n = r.i32();
  r.array(n, 4 + 1 + 8 + 8);
  const std::int32_t b = r.i32();
  r.array(b, 4 + 8 + 8 + 4 + 8 + 8);
  return r.ok();
}

bool arraysFit(const map_tile_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(8 + 8 + 8 + 4 + 4 + 16);
  r.array(r.i32(), 8);
  const std::int32_t agents = r.i32();
  r.array(agents, 8);
  poses(r, agents);  // poses[n_agents]
  return r.ok();
}

bool arraysFit(const metrics_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(8 + 8 + 8 + 32 + 4 + 1 + 48);
  r.str();                // power
  r.skip(8 + 8 + 8 + 8);  // seed, min_separation, avoidance_active, obstacle_incursions
  r.array(r.i32(), 8 + 1);
  return r.ok();
}

bool arraysFit(const repair_t*, const void* data, int size) {
  Reader r(data, size);
  r.skip(8);
  r.header();
  r.skip(1 + 4);  // kind, agent
  r.array(r.i32(), 8);
  return r.ok();
}

namespace {
template <class V>
void fit(V& v, std::int32_t count) {
  v.resize(static_cast<std::size_t>(std::max<std::int32_t>(0, count)));
}
}  // namespace

void fitArrays(tick_t& m) {
  fit(m.poses, m.n_agents);
  fit(m.contributors, m.n_contributors);
}

void fitArrays(coverage_delta_t& m) { fit(m.increments, m.n); }

void fitArrays(objectives_t& m) {
  fit(m.objective_id, m.n_agents);
  fit(m.has_point, m.n_agents);
  fit(m.point_x, m.n_agents);
  fit(m.point_y, m.n_agents);
  fit(m.blob_id, m.n_blobs);
  fit(m.blob_x, m.n_blobs);
  fit(m.blob_y, m.n_blobs);
  fit(m.blob_cells, m.n_blobs);
  fit(m.blob_error, m.n_blobs);
  fit(m.blob_born, m.n_blobs);
}

void fitArrays(map_tile_t& m) {
  fit(m.values, m.n);
  fit(m.applied_tick, m.n_agents);
  fit(m.poses, m.n_agents);
}

void fitArrays(metrics_t& m) {
  fit(m.path_length, m.n_agents);
  fit(m.present, m.n_agents);
}

void fitArrays(repair_t& m) { fit(m.ticks, m.n); }

MessageLimits messageLimits(const Scenario& scenario, const Domain& domain) {
  MessageLimits l;
  l.agents = scenario.agentCount();
  l.sizeX = domain.sizeX();
  l.sizeY = domain.sizeY();
  l.totalTicks = static_cast<std::int64_t>(scenario.steps());
  l.dt = scenario.dt;
  // A footprint's box spans the cells of [p − R, p + R]: at most ⌈2R/h⌉ + 1, one more at a
  // cell edge.
  double radius = 0.0;
  for (const AgentClass& c : scenario.classes) radius = std::max(radius, c.motion.radius);
  const double side = std::ceil(2.0 * radius / domain.resolution()) + 2.0;
  l.maxPatchSide = side < kMaxPatchSide ? static_cast<int>(side) : kMaxPatchSide;
  return l;
}

bool isTimeOf(double t, double expected, double dt) {
  return finite(t) && std::abs(t - expected) <= 1e-6 * dt + 1e-12 * std::abs(expected);
}

namespace {
// A tick of the mission, and its time t_k = k·dt.
bool tickOk(std::int64_t k, const MessageLimits& l) { return k >= 0 && k <= l.totalTicks; }
bool tickTimeOk(std::int64_t k, double t, const MessageLimits& l) {
  return tickOk(k, l) && isTimeOf(t, static_cast<double>(k) * l.dt, l.dt);
}
// A step k (a deposit, a command) is over [t_k, t_k+1]: the last tick has none.
bool stepOk(std::int64_t k, const MessageLimits& l) { return k >= 0 && k < l.totalTicks; }
// [x0, x0 + w) meets [0, size), in 64 bits.
bool meets(std::int32_t x0, std::int32_t w, int size) {
  return (x0 < size) && (static_cast<std::int64_t>(x0) + w > 0);
}

// The team's poses at index i = agent i: positions, velocities, headings and path lengths
// finite.
bool posesValid(const std::vector<pose_t>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const pose_t& p = poses[i];
    if (p.agent != static_cast<std::int32_t>(i) || !finite(p.x) || !finite(p.y) || !finite(p.vx) ||
        !finite(p.vy) || !finite(p.theta) || !finite(p.path_length) || p.path_length < 0.0)
      return false;
  }
  return true;
}
}  // namespace

bool isValid(const tick_t& m, const MessageLimits& l) {
  if (m.sender != kSimName || m.n_agents != l.agents || m.total_ticks != l.totalTicks ||
      !tickTimeOk(m.tick, m.t, l) || !posesValid(m.poses))
    return false;
  // A pose of this tick, or an older one (a robot's last measured pose, cov-sim --poses
  // measured) with its tick's time.
  for (int i = 0; i < m.n_agents; ++i) {
    const pose_t& p = m.poses[static_cast<std::size_t>(i)];
    if (p.tick == m.tick ? p.t != m.t : p.tick > m.tick || !tickTimeOk(p.tick, p.t, l))
      return false;
  }
  int prev = -1;
  for (int c : m.contributors) {
    if (!agentOk(c, l) || c <= prev) return false;  // ids, increasing
    prev = c;
  }
  return true;
}

bool isValid(const pose_t& m, const MessageLimits& l) {
  const bool whenOk = m.tick == -1 ? m.t == 0.0 : tickTimeOk(m.tick, m.t, l);
  return agentOk(m.agent, l) && robotOf(m.sender, l.agents) == m.agent && whenOk && finite(m.x) &&
         finite(m.y) && finite(m.vx) && finite(m.vy) && finite(m.theta) && finite(m.path_length) &&
         m.path_length >= 0.0;
}

bool isValid(const command_t& m, const MessageLimits& l) {
  return agentOk(m.agent, l) && agentOf(m.sender, l.agents) == m.agent && stepOk(m.tick, l) &&
         tickTimeOk(m.tick, m.t, l) && finite(m.ux) && finite(m.uy) && finite(m.v) &&
         finite(m.omega) && finite(m.power) && m.power >= 0.0 && finite(m.varsigma) &&
         finite(m.w_loc) && finite(m.w_glo) && m.objective_id >= -1 && finite(m.objective_x) &&
         finite(m.objective_y);
}

bool isValid(const coverage_delta_t& m, const MessageLimits& l) {
  // From the depositing agent, or from the coordinator answering a repair (repair_t).
  const bool senderOk = agentOf(m.sender, l.agents) == m.agent || m.sender == kCoordinatorName;
  // An empty patch (a footprint off the grid) or a rectangle that meets the grid.
  const bool rectOk =
      m.n == 0 || (meets(m.cx0, m.width, l.sizeX) && meets(m.cy0, m.height, l.sizeY));
  return agentOk(m.agent, l) && senderOk && stepOk(m.tick, l) && m.prev_tick >= -1 &&
         m.prev_tick < m.tick && isTimeOf(m.stamp, static_cast<double>(m.tick + 1) * l.dt, l.dt) &&
         m.width >= 0 && m.height >= 0 && m.width <= l.maxPatchSide && m.height <= l.maxPatchSide &&
         static_cast<std::int64_t>(m.n) == static_cast<std::int64_t>(m.width) * m.height &&
         rectOk && allFinite(m.increments);
}

bool isValid(const objectives_t& m, const MessageLimits& l) {
  if (m.sender != kCoordinatorName || m.n_agents != l.agents || !tickTimeOk(m.tick, m.t, l) ||
      m.n_blobs < 0)
    return false;
  for (std::int32_t id : m.objective_id)
    if (id < -1) return false;  // -1: a point that stands for no objective
  for (std::int32_t cells : m.blob_cells)
    if (cells < 0) return false;
  for (double born : m.blob_born)
    if (!(born >= 0.0 && born <= m.t + l.dt)) return false;  // NaN fails too
  return allFinite(m.point_x) && allFinite(m.point_y) && allFinite(m.blob_x) &&
         allFinite(m.blob_y) && allFinite(m.blob_error);
}

bool isValid(const map_tile_t& m, const MessageLimits& l) {
  // The coordinator's keyframe, or an agent's map asked for by a repair (repair_t KEYFRAME).
  if (m.sender != kCoordinatorName && agentOf(m.sender, l.agents) < 0) return false;
  // A keyframe's number is its tick's (keyframeNumber: tick·256 + the sender's keyframes
  // before it at that tick); the map holds deposits of the steps before its tick.
  if (!tickTimeOk(m.tick, m.t, l) || m.keyframe < 0 || m.keyframe / kKeyframesPerTick != m.tick)
    return false;
  for (std::int64_t a : m.applied_tick)
    if (a < -1 || a >= m.tick) return false;
  // The tile inside the grid, compared without sums that could overflow (cx0 ≥ 0 first), and
  // no more tiles than cells: a receiver allocates a flag per tile.
  const std::int64_t cells = static_cast<std::int64_t>(l.sizeX) * l.sizeY;
  return m.tile_count > 0 && m.tile_count <= cells && m.tile_index >= 0 &&
         m.tile_index < m.tile_count && m.cx0 >= 0 && m.cy0 >= 0 && m.cx0 < l.sizeX &&
         m.cy0 < l.sizeY && m.width > 0 && m.height > 0 && m.width <= l.sizeX - m.cx0 &&
         m.height <= l.sizeY - m.cy0 &&
         static_cast<std::int64_t>(m.n) == static_cast<std::int64_t>(m.width) * m.height &&
         m.n_agents == l.agents && allFinite(m.values) && posesValid(m.poses);
}

bool isValid(const metrics_t& m, const MessageLimits& l) {
  const bool distributionOk =
      !m.has_distribution ||
      (finite(m.lambda_min) && finite(m.lambda_q1) && finite(m.lambda_median) &&
       finite(m.lambda_q3) && finite(m.lambda_max) && finite(m.lambda_mean));
  for (double d : m.path_length)
    if (!(d >= 0.0 && d < kInfinity)) return false;
  return m.sender == kSimName && m.total_ticks == l.totalTicks && tickTimeOk(m.tick, m.t, l) &&
         m.n_agents == l.agents && finite(m.error) && finite(m.rms_error) && finite(m.mean_error) &&
         finite(m.mean_power) && m.objectives >= 0 && distributionOk &&
         (m.min_separation >= 0.0 || m.min_separation == -1.0) && m.min_separation < kInfinity &&
         m.avoidance_active >= 0 && m.obstacle_incursions >= 0;
}

bool isValid(const status_t& m, const MessageLimits& l) {
  // The process and agent its sender is: an agent says "cov-agent" and its index, the
  // others their own name and -1.
  const int agent = agentOf(m.sender, l.agents);
  const bool whoOk = agent >= 0
                         ? m.process == kAgentProcess && m.agent == agent
                         : isTeamName(m.sender, l.agents) && m.process == m.sender && m.agent == -1;
  // tick: the last step handled, -1 before a map (an unsynced replica).
  // last_delta: an agent's last delta step, -1 for none and for the others.
  return whoOk && m.state >= status_t::STARTING && m.state <= status_t::STOPPED && m.tick >= -1 &&
         m.tick <= l.totalTicks && m.last_delta >= -1 && m.last_delta < l.totalTicks &&
         (agent >= 0 || m.last_delta == -1);
}

bool isValid(const repair_t& m, const MessageLimits& l) {
  if (!isTeamName(m.sender, l.agents)) return false;
  if (m.kind < repair_t::TICK || m.kind > repair_t::KEYFRAME) return false;
  if (m.kind == repair_t::DELTA ? !agentOk(m.agent, l) : m.agent < -1 || m.agent >= l.agents)
    return false;
  if (m.kind != repair_t::DELTA && m.kind != repair_t::KEYFRAME && m.agent != -1) return false;
  if (m.n < 0 || m.n > kMaxRepairTicks || (m.kind == repair_t::KEYFRAME && m.n != 0)) return false;
  for (std::int64_t t : m.ticks)
    if (!tickOk(t, l)) return false;
  return true;
}

}  // namespace cov::net
