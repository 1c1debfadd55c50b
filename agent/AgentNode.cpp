#include "AgentNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>

#include <cstdio>

namespace cov {

namespace {
// A keyframe published less than this after we started listening may lack a delta sent just
// before we listened (still on its way to the coordinator) [µs]: the bus latency, with margin.
constexpr std::int64_t kKeyframeGuard = 20000;
}  // namespace

AgentNode::AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options)
    : ReplicaNode(lcm, scenario, options,
                  {net::kAgentProcess, options.agentId, net::agentName(options.agentId)}),
      id_(options.agentId),
      dt_(scenario.dt),
      periodSteps_(objectivePeriodSteps(scenario)),
      controller_(makeAgentController(scenario, options.agentId, options.power)),
      keyframeNotBefore_(net::nowUtime() + kKeyframeGuard) {
  endpoint_.subscribe<objectives_t>(net::kObjectivesChannel, &AgentNode::onObjectives, this,
                                    inWindow<objectives_t>());
  endpoint_.subscribe<map_tile_t>(net::kMapTileChannel, &AgentNode::onTile, this,
                                  inWindow<map_tile_t>());
}

void AgentNode::onFirstTick(const tick_t& m) {
  firstTickTime_ = m.t;
  if (m.tick == 0) {
    replica_.startEmpty();
    return;
  }
  lateStart_ = true;
  if (!options_.quiet)
    std::fprintf(stderr, "cov-agent-%d: first tick %lld (t = %g): waiting for a keyframe\n", id_,
                 static_cast<long long>(m.tick), m.t);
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

bool AgentNode::onLoss(const tick_t& m) {
  // A delta (or a tick) was lost: our copy is wrong; rebuild it from the next keyframe.
  std::fprintf(stderr,
               "cov-agent-%d: lost deltas before tick %lld: rebuilding the map from the next "
               "keyframe\n",
               id_, static_cast<long long>(m.tick));
  replica_.desync();
  keyframeNotBefore_ = net::nowUtime() + kKeyframeGuard;
  ++resyncs_;
  return true;
}

bool AgentNode::onStep(const tick_t& m) {
  if (queuedTicks() > 1) return true;  // a newer tick is waiting: this one is past (we were absent)
  if (m.tick <= decidedTick_) return true;
  if (life_.ended()) return true;  // catching up after the end: nobody waits for a decision
  const bool objectiveTick = static_cast<std::size_t>(m.tick) % periodSteps_ == 0;
  if (options_.mode == net::Mode::kLockstep && objectiveTick && objectivesTick_ < m.tick &&
      !objectivesWait_.expired(m.tick, net::nowSeconds(), options_.deadline))
    return false;
  decide(m);
  return true;
}

void AgentNode::decide(const tick_t& m) {
  const pose_t& pose = m.poses[static_cast<std::size_t>(id_)];
  const Vec2 p(pose.x, pose.y);
  const AgentDecision& d = controller_.decide(replica_.map(), p, assignment_.point, dt_);
  decidedTick_ = m.tick;
  ++decisions_;
  const CoveragePatch& dep = controller_.deposit();
  for (double v : dep.increments) deposited_ += v;
  replica_.addDeposit(id_, m.tick, dep);
  // The delta before the command: once cov-sim counts us as a contributor of this step (on
  // the command), our delta is already on its way to every map copy.
  net::toMessage(dep, id_, m.tick, deltaMsg_);
  endpoint_.publish(net::kDeltaChannel, deltaMsg_);

  net::toMessage(d, assignment_, id_, m.tick, m.t, commandMsg_);
  commandMsg_.tick_utime = m.utime;
  endpoint_.publish(net::kCommandChannel, commandMsg_);
}

void AgentNode::printSummary(bool interrupted) const {
  std::fprintf(
      stderr,
      "cov-agent-%d: %s at tick %lld, %lld decisions, deposited %.6g, late start %s, "
      "map rms error %.6g, late deltas discarded %lld applied %lld missing %lld, resyncs %lld\n",
      id_, interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
      static_cast<long long>(decisions_), deposited_, lateStart_ ? "yes" : "no",
      replica_.map().rmsError(), static_cast<long long>(replica_.lateDiscarded()),
      static_cast<long long>(replica_.lateApplied()),
      static_cast<long long>(replica_.missingDeltas()), static_cast<long long>(resyncs_));
}

}  // namespace cov
