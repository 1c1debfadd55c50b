#include "CoordinatorNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>

#include <cstdio>

namespace cov {

CoordinatorNode::CoordinatorNode(lcm::LCM& lcm, const Scenario& scenario,
                                 const net::NodeOptions& options)
    : ReplicaNode(lcm, scenario, options, {net::kCoordinatorName, -1, net::kCoordinatorName}),
      periodSteps_(objectivePeriodSteps(scenario)),
      keyframeSteps_(stepsOf(options.keyframeEvery, scenario.dt)),
      selector_(makeObjectiveSelector(scenario.objectives)),
      assignments_(static_cast<std::size_t>(scenario.agentCount())),
      kinematics_(teamKinematics(scenario)),
      positions_(static_cast<std::size_t>(scenario.agentCount()), Vec2(0, 0)),
      heard_(scenario.agentCount(), net::repairWindowSteps(scenario.dt)),
      lastHeard_(static_cast<std::size_t>(scenario.agentCount()), -1e9) {}

void CoordinatorNode::onFirstTick(const tick_t& m) {
  firstTick_ = m.tick;
  if (m.tick == 0) {
    replica_.startEmpty();
    return;
  }
  // A restarted coordinator: the agents hold the map; ask them (keyframeSource) until one
  // answers with its replica (docs/ARCHITECTURE.md "Restarts").
  std::fprintf(stderr,
               "cov-coordinator: started at tick %lld: rebuilding the map from an agent's\n",
               static_cast<long long>(m.tick));
}

int CoordinatorNode::keyframeSource() {
  // The next agent present in the newest tick after the one asked last: one that does not
  // answer within kKeyframeRequestEvery is passed over for another.
  const int n = scenario_.agentCount();
  const tick_t* t = newestTick();
  for (int step = 1; step <= n; ++step) {
    const int a = (askedAgent_ + step) % n;
    if (!t || t->poses[static_cast<std::size_t>(a)].present) {
      askedAgent_ = a;
      return a;
    }
  }
  askedAgent_ = (askedAgent_ + 1) % n;  // nobody present: ask anyway, in turn
  return askedAgent_;
}

bool CoordinatorNode::onStep(const tick_t& m) {
  const auto k = static_cast<std::size_t>(m.tick);
  // A tick already answered comes again only as a repeat, which onRepeatedTick answers.
  if (k % periodSteps_ == 0 && m.tick > objectivesTick_) publishObjectives(m);
  if (k % keyframeSteps_ == 0 && m.tick > lastKeyframeTick_) publishPeriodicKeyframe();
  return true;
}

void CoordinatorNode::onLastTick(const tick_t& m) {
  if (m.tick > lastKeyframeTick_) publishPeriodicKeyframe();  // the final map, for logs and checks
}

void CoordinatorNode::publishObjectives(const tick_t& m) {
  // Algorithm 1 on Λ(t_k) and the poses of tick k, as Mission::step does at its start.
  net::controlledPoints(m, kinematics_, positions_);
  selector_->update(replica_.map(), positions_, assignments_);
  objectivesTick_ = m.tick;
  ++objectivesPublished_;
  net::toMessage(assignments_, selector_->objectives(), m.tick, m.t, objectivesMsg_);
  endpoint_.publish(net::kObjectivesChannel, objectivesMsg_);
}

void CoordinatorNode::publishPeriodicKeyframe() {
  lastKeyframeTick_ = replica_.tick();
  publishKeyframe();
}

void CoordinatorNode::onRepeatedTick(const tick_t& m) {
  // cov-sim (or an agent) lacks our objectives of this tick: send them again.
  if (m.tick != objectivesTick_ || m.tick != objectivesMsg_.tick) return;
  endpoint_.publish(net::kObjectivesChannel, objectivesMsg_);
  ++repair_.answers;
}

void CoordinatorNode::onDeltaHeard(const coverage_delta_t& m) {
  const double now = net::nowSeconds();
  lastHeard_[static_cast<std::size_t>(m.agent)] = now;
  if (auto* s = heard_.find(m.agent, m.tick)) {
    s->sentAt = now;  // a copy just went out (an answer): no need for ours
    return;
  }
  heard_.put(m.agent, m.tick, m, now);
}

void CoordinatorNode::answerRepair(const repair_t& m) {
  // The owner answers first; we answer a repeated request (its answer was lost) or for an
  // owner we have not heard lately (docs/ARCHITECTURE.md "Repair").
  if (m.kind != repair_t::DELTA) return;
  const double now = net::nowSeconds();
  const bool silent = now - lastHeard_[static_cast<std::size_t>(m.agent)] > net::kOwnerSilent;
  for (std::int64_t k : m.ticks) {
    auto* s = heard_.find(m.agent, k);
    if (!s) continue;
    const bool repeated = s->askedAt > 0.0 && now - s->askedAt >= net::kRepeatedRequest;
    if (s->askedAt < 0.0) s->askedAt = now;
    if ((repeated || silent) && net::answerNow(*s, now)) {
      endpoint_.publish(net::kDeltaChannel, s->msg);
      ++repair_.answers;
    }
  }
}

void CoordinatorNode::printSummary(bool interrupted) const {
  std::fprintf(stderr,
               "cov-coordinator: %s at tick %lld, first tick %lld, %lld keyframes, %lld "
               "objectives, map rms error %.6g, late deltas discarded %lld applied %lld missing "
               "%lld\n",
               interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
               static_cast<long long>(firstTick_), static_cast<long long>(keyframesPublished()),
               static_cast<long long>(objectivesPublished_), replica_.map().rmsError(),
               static_cast<long long>(replica_.lateDiscarded()),
               static_cast<long long>(replica_.lateApplied()),
               static_cast<long long>(replica_.missingDeltas()));
}

}  // namespace cov
