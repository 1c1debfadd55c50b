#include "AgentNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>

#include <algorithm>
#include <cstdio>

namespace cov {

namespace {
// A keyframe published less than this after we started listening may lack a delta sent just
// before we listened (still on its way to the coordinator) [µs]: the bus latency, with margin.
constexpr std::int64_t kKeyframeGuard = 20000;
}  // namespace

AgentNode::AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options)
    : scenario_(scenario),
      options_(options),
      id_(options.agentId),
      agents_(scenario.agentCount()),
      dt_(scenario.dt),
      periodSteps_(objectivePeriodSteps(scenario)),
      endpoint_(lcm, options.mission, net::agentName(options.agentId), options.queueCapacity),
      replica_(scenario.buildDomain(), scenario.A, scenario.B, scenario.dt, scenario.agentCount(),
               options.mode),
      controller_(makeAgentController(scenario, options.agentId, options.power)),
      keyframeNotBefore_(net::nowUtime() + kKeyframeGuard) {
  limits_ = {agents_, replica_.map().domain().sizeX(), replica_.map().domain().sizeY()};
  endpoint_.subscribe<tick_t>(net::kTickChannel, &AgentNode::onTick, this,
                              [this](const tick_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<coverage_delta_t>(
      net::kDeltaChannel, &AgentNode::onDelta, this,
      [this](const coverage_delta_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<objectives_t>(
      net::kObjectivesChannel, &AgentNode::onObjectives, this,
      [this](const objectives_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<map_tile_t>(net::kMapTileChannel, &AgentNode::onTile, this,
                                  [this](const map_tile_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<status_t>(net::kStatusChannel, &AgentNode::onStatus, this,
                                [this](const status_t& m) { return net::isValid(m, limits_); });
  deltaMsg_.agent = id_;
  commandMsg_.agent = id_;
}

void AgentNode::onTick(const tick_t& m) {
  if (!life_.isStarted()) {
    life_.started();
    firstTickTime_ = m.t;
    if (m.tick == 0) {
      replica_.startEmpty();
    } else {
      lateStart_ = true;
      if (!options_.quiet)
        std::fprintf(stderr, "cov-agent-%d: first tick %lld (t = %g): waiting for a keyframe\n",
                     id_, static_cast<long long>(m.tick), m.t);
    }
  }
  ticks_.push_back(m);
  process();
}

void AgentNode::onDelta(const coverage_delta_t& m) {
  if (m.agent == id_) return;  // our own deposit is added locally
  replica_.addDelta(m);
  if (life_.ended())
    replica_.applyDue();
  else
    process();
}

void AgentNode::onObjectives(const objectives_t& m) {
  if (m.tick < objectivesTick_) return;
  objectivesTick_ = m.tick;
  assignment_ = net::assignmentOf(m, id_);
  process();
}

void AgentNode::onTile(const map_tile_t& m) {
  // Keyframes published before we listened may miss deltas we never saw: wait for a newer one.
  if (replica_.addTile(m, keyframeNotBefore_)) {
    std::fprintf(stderr,
                 "cov-agent-%d: synced from keyframe %lld at t = %.17g (first tick seen at t = "
                 "%.17g, %.6g time units later)\n",
                 id_, static_cast<long long>(m.keyframe), m.t, firstTickTime_,
                 m.t - firstTickTime_);
    process();
  }
}

void AgentNode::onStatus(const status_t& m) {
  if (m.process == "cov-sim" && (m.state == status_t::DONE || m.state == status_t::STOPPED))
    life_.end(net::nowSeconds());
}

void AgentNode::process() {
  while (!ticks_.empty()) {
    const tick_t& m = ticks_.front();
    if (!replica_.synced() || m.tick < replica_.tick()) {
      ticks_.pop_front();  // before our keyframe, or stale
      continue;
    }
    // Lockstep: wait for the previous step's deltas, at most the deadline (then the delta
    // was lost on the bus: go on without it, counted, and rebuild the map below).
    if (!replica_.advanceTo(m, life_.forcingEnd() || deltaWait_.expired(m.tick, net::nowSeconds(),
                                                                        options_.deadline)))
      return;
    if (replica_.takeLoss()) {
      // A delta (or a tick) was lost: our copy is wrong; rebuild it from the next keyframe.
      std::fprintf(stderr,
                   "cov-agent-%d: lost deltas before tick %lld: rebuilding the map from "
                   "the next keyframe\n",
                   id_, static_cast<long long>(m.tick));
      replica_.desync();
      keyframeNotBefore_ = net::nowUtime() + kKeyframeGuard;
      ++resyncs_;
      ticks_.pop_front();
      continue;
    }
    if (m.tick >= m.total_ticks) {
      ticks_.clear();
      life_.end(net::nowSeconds());
      return;
    }
    if (ticks_.size() > 1) {  // a newer tick is waiting: this one is past (we were absent)
      ticks_.pop_front();
      continue;
    }
    if (m.tick <= decidedTick_) {
      ticks_.pop_front();
      continue;
    }
    if (life_.ended()) {  // catching up after the end: nobody waits for a decision
      ticks_.pop_front();
      continue;
    }
    const bool objectiveTick = static_cast<std::size_t>(m.tick) % periodSteps_ == 0;
    if (options_.mode == net::Mode::kLockstep && objectiveTick && objectivesTick_ < m.tick &&
        !objectivesWait_.expired(m.tick, net::nowSeconds(), options_.deadline))
      return;
    decide(m);
    ticks_.pop_front();
  }
}

void AgentNode::decide(const tick_t& m) {
  const pose_t& pose = m.poses[static_cast<std::size_t>(id_)];
  const Vec2 p(pose.x, pose.y);
  const std::optional<Vec2>& objective = assignment_.point;
  const AgentDecision& d = controller_.decide(replica_.map(), p, objective, dt_);
  decidedTick_ = m.tick;
  ++decisions_;
  const CoveragePatch& dep = controller_.deposit();
  for (double v : dep.increments) deposited_ += v;
  replica_.addDeposit(id_, m.tick, dep);
  // The delta before the command: once cov-sim counts us as a contributor of this step (on
  // the command), our delta is already on its way to every map copy.
  net::toMessage(dep, id_, m.tick, deltaMsg_);
  endpoint_.publish(net::kDeltaChannel, deltaMsg_);

  command_t& c = commandMsg_;
  c.tick = m.tick;
  c.t = m.t;
  c.ux = d.motion.u.x();
  c.uy = d.motion.u.y();
  c.power = d.power;
  c.varsigma = d.motion.varsigma;
  c.w_loc = d.motion.wLoc;
  c.w_glo = d.motion.wGlo;
  c.objective_id = assignment_.objectiveId;
  c.has_objective = objective.has_value();
  c.objective_x = objective ? objective->x() : 0.0;
  c.objective_y = objective ? objective->y() : 0.0;
  c.tick_utime = m.utime;
  endpoint_.publish(net::kCommandChannel, c);
}

void AgentNode::poll() {
  const double now = net::nowSeconds();
  if (!ticks_.empty() && !life_.ended()) process();  // a wait may have run out
  if (life_.heartbeatDue(now))
    publishStatus(life_.isStarted() ? status_t::RUNNING : status_t::READY);
  // Lockstep waits (deltas of a step, objectives of a tick) end after the deadline: what has
  // not come by then was lost on the bus, counted, and the map rebuilt from a keyframe.
  const bool atEnd = replica_.tick() >= static_cast<std::int64_t>(scenario_.steps());
  if (life_.finish(
          now, atEnd, [this] { process(); }, [this] { replica_.applyDue(); }))
    done_ = true;
}

void AgentNode::publishStatus(std::int8_t state) {
  endpoint_.publishStatus("cov-agent", id_, state, replica_.tick());
  life_.heartbeatSent(net::nowSeconds());
}

void AgentNode::finish(bool interrupted) {
  publishStatus(interrupted ? status_t::STOPPED : status_t::DONE);
  if (!options_.dumpMap.empty()) net::writeMapFile(options_.dumpMap, replica_.map());
  std::fprintf(
      stderr,
      "cov-agent-%d: %s at tick %lld, %lld decisions, deposited %.6g, late start %s, "
      "map rms error %.6g, late deltas discarded %lld applied %lld missing %lld, resyncs %lld\n",
      id_, interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
      static_cast<long long>(decisions_), deposited_, lateStart_ ? "yes" : "no",
      replica_.map().rmsError(), static_cast<long long>(replica_.lateDiscarded()),
      static_cast<long long>(replica_.lateApplied()),
      static_cast<long long>(replica_.missingDeltas()), static_cast<long long>(resyncs_));
  std::fprintf(stderr, "cov-agent-%d: counters: %s\n", id_, endpoint_.counters().line().c_str());
}

}  // namespace cov
