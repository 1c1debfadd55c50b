#include <cov/analysis/TeamView.h>
#include <cov/mission/Team.h>
#include <cov/net/Messages.h>

#include <algorithm>
#include <cmath>

namespace cov::analysis {

TeamView::TeamView(const Scenario& scenario, double sampleEvery, int lagSteps)
    : dt_(scenario.dt),
      total_(static_cast<std::int64_t>(scenario.steps())),
      sampleSteps_(static_cast<std::int64_t>(stepsOf(sampleEvery, scenario.dt))),
      lag_(lagSteps),
      replica_(scenario.buildDomain(), scenario.A, scenario.B, scenario.dt, scenario.agentCount(),
               net::Mode::kLockstep),
      agents_(static_cast<std::size_t>(scenario.agentCount())) {
  const std::vector<int> classes = teamClasses(scenario);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentClass& c = scenario.classes[static_cast<std::size_t>(classes[i])];
    agents_[i].radius = c.motion.radius;
  }
  kinematics_ = teamKinematics(scenario);
}

void TeamView::startTracking() {
  firstTick_ = tick();
  tracker_.start(map(),
                 static_cast<std::size_t>(std::max<std::int64_t>(0, total_ - firstTick_)) + 1);
  distribution_.clear();
  if (tick() % sampleSteps_ == 0 || tick() == total_)
    distribution_.push_back({map().time(), coverageDistribution(map())});
  have_.erase(have_.begin(), have_.lower_bound(tick()));
  commands_.erase(commands_.begin(), commands_.lower_bound(tick()));
  if (onStep) onStep(*this);
}

void TeamView::onTick(const tick_t& m) {
  simSeen_ = true;
  if (synced() && m.tick <= tick()) return;
  tickContributors_[m.tick] = m.contributors;
  poses_[m.tick] = m.poses;
  if (!synced() && m.tick == 0) {
    replica_.startEmpty();
    startTracking();
  }
  tryAdvance(false);
}

void TeamView::onCommand(const command_t& m) {
  if (synced() && m.tick < tick()) return;
  // The first command of a tick is the one cov-sim stepped with: a copy sent again is the
  // same, a pose timeout's zero command (docs/ARCHITECTURE.md "Realtime") comes after it.
  commands_[m.tick].try_emplace(m.agent, m);
}

void TeamView::onDelta(const coverage_delta_t& m) {
  AgentView& a = agents_[static_cast<std::size_t>(m.agent)];
  a.seen = true;
  if (!simSeen_) {
    // No poses on the bus (robots without cov-sim): the centre of the footprint's rectangle.
    const Domain::Geometry& g = map().domain().geometry();
    a.position = Vec2(g.xMin + (m.cx0 + 0.5 * m.width) * g.resolution,
                      g.yMin + (m.cy0 + 0.5 * m.height) * g.resolution);
  }
  if (!synced() && m.tick == 0 && !simSeen_) {
    replica_.startEmpty();
    startTracking();
  }
  if (!synced() || m.tick >= tick()) {
    have_[m.tick].insert(m.agent);
    maxDeltaTick_ = std::max(maxDeltaTick_, m.tick);
  }
  replica_.addDelta(m);
  tryAdvance(false);
}

void TeamView::onObjectives(const objectives_t& m) {
  if (synced() && m.tick < tick()) return;
  objectivesByTick_[m.tick] = m;
}

void TeamView::onTile(const map_tile_t& m) {
  if (synced()) return;
  if (replica_.addTile(m, 0)) {
    startTracking();
    tryAdvance(false);
  }
}

void TeamView::finish() { tryAdvance(true); }

std::optional<std::vector<int>> TeamView::contributors(std::int64_t k, bool force) const {
  static const std::set<int> kNone;
  auto h = have_.find(k);
  const std::set<int>& have = h == have_.end() ? kNone : h->second;
  auto it = tickContributors_.find(k + 1);
  if (it != tickContributors_.end()) {
    // cov-sim named the deposits of step k that are in the truth: wait for those.
    for (int c : it->second)
      if (have.count(c) == 0 && !force) return std::nullopt;
    return it->second;
  }
  const bool complete = !simSeen_ && have.size() == agents_.size();
  if (!complete && !force) return std::nullopt;
  return std::vector<int>(have.begin(), have.end());  // increasing agent id
}

void TeamView::tryAdvance(bool atEnd) {
  while (synced() && tick() < total_) {
    const std::int64_t k = tick();
    const bool force = maxDeltaTick_ >= k + lag_ || (atEnd && maxDeltaTick_ > k);
    const auto c = contributors(k, force);
    if (!c) return;
    step(k, *c);
  }
}

void TeamView::step(std::int64_t k, const std::vector<int>& contributors) {
  tick_t m;
  m.tick = k + 1;
  m.t = static_cast<double>(k + 1) * dt_;
  m.contributors = contributors;
  m.n_contributors = static_cast<std::int32_t>(contributors.size());
  replica_.advanceTo(m, true);  // the contributors whose delta never came are counted missing

  // K over the step as cov-sim averages it: the contributors' commanded K over the team.
  double powerSum = 0.0;
  auto cmds = commands_.find(k);
  auto poses = poses_.find(k + 1);
  for (int c : contributors) {
    AgentView& a = agents_[static_cast<std::size_t>(c)];
    if (cmds == commands_.end()) continue;
    auto jt = cmds->second.find(c);
    if (jt == cmds->second.end()) continue;
    AgentDecision commanded;
    net::fromMessage(jt->second, commanded);
    powerSum += commanded.power;
    a.power = commanded.power;
    a.u = commanded.motion.u;
    if (poses == poses_.end()) {  // no cov-sim: the commanded motion, limited as cov-sim does
      const Kinematics& kin = kinematics_[static_cast<std::size_t>(c)];
      a.pathLength += kin.distance(kin.bounded(a.u), kin.bounded(commanded.base), dt_);
    }
  }
  if (poses != poses_.end()) {
    for (const pose_t& p : poses->second) {
      if (p.agent < 0 || static_cast<std::size_t>(p.agent) >= agents_.size()) continue;
      AgentView& a = agents_[static_cast<std::size_t>(p.agent)];
      a.seen = true;
      a.poseKnown = true;
      a.position = kinematics_[static_cast<std::size_t>(p.agent)].controlledPoint(net::poseOf(p));
      a.pathLength += std::hypot(p.vx, p.vy) * dt_;  // cov-sim's sum: |velocity held| · dt
    }
  }
  // The objectives cov-sim counted over step k: the last update computed for a tick <= k.
  auto ob = objectivesByTick_.upper_bound(k);
  if (ob != objectivesByTick_.begin()) {
    const objectives_t& o = std::prev(ob)->second;
    objectiveCount_ = o.n_blobs;
    net::fromMessage(o, objectives_);
    for (std::size_t i = 0; i < agents_.size() && i < o.objective_id.size(); ++i) {
      const ObjectiveAssignment a = net::assignmentOf(o, static_cast<int>(i));
      agents_[i].objectiveId = a.objectiveId;
      agents_[i].objectivePoint = a.point;
    }
    objectivesByTick_.erase(objectivesByTick_.begin(), std::prev(ob));
  }

  commands_.erase(commands_.begin(), commands_.upper_bound(k));
  have_.erase(have_.begin(), have_.upper_bound(k));
  poses_.erase(poses_.begin(), poses_.upper_bound(k + 1));
  tickContributors_.erase(tickContributors_.begin(), tickContributors_.upper_bound(k + 1));

  tracker_.record(map(), powerSum / static_cast<double>(agents_.size()), objectiveCount_);
  if (tick() % sampleSteps_ == 0 || tick() == total_)
    distribution_.push_back({map().time(), coverageDistribution(map())});
  if (onStep) onStep(*this);
}

report::RunResult TeamView::result(std::uint64_t seed, const std::string& power) const {
  report::RunResult r;
  r.seed = seed;
  r.power = power;
  r.samples = tracker_.samples();
  r.distribution = distribution_;
  for (const AgentView& a : agents_) r.pathLengths.push_back(a.pathLength);
  return r;
}

}  // namespace cov::analysis
