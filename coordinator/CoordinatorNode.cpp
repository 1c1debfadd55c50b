#include "CoordinatorNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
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
      positions_(static_cast<std::size_t>(scenario.agentCount()), Vec2(0, 0)) {}

void CoordinatorNode::onFirstTick(const tick_t& m) {
  // A restarted coordinator has no keyframe to learn from: it starts from the first tick it
  // sees with an empty map (documented limitation; the agents keep theirs).
  if (m.tick != 0)
    std::fprintf(stderr, "cov-coordinator: warning: started at tick %lld, map from empty\n",
                 static_cast<long long>(m.tick));
  replica_.startEmpty();
}

bool CoordinatorNode::onStep(const tick_t& m) {
  const auto k = static_cast<std::size_t>(m.tick);
  if (k % periodSteps_ == 0 && m.tick > objectivesTick_) publishObjectives(m);
  if (k % keyframeSteps_ == 0 && m.tick > lastKeyframeTick_) publishKeyframe();
  return true;
}

void CoordinatorNode::onLastTick(const tick_t& m) {
  if (m.tick > lastKeyframeTick_) publishKeyframe();  // the final map, for logs and checks
}

void CoordinatorNode::publishObjectives(const tick_t& m) {
  // Algorithm 1 on Λ(t_k) and the poses of tick k, as Mission::step does at its start.
  for (std::size_t i = 0; i < positions_.size(); ++i)
    positions_[i] = Vec2(m.poses[i].x, m.poses[i].y);
  selector_->update(replica_.map(), positions_, assignments_);
  objectivesTick_ = m.tick;
  net::toMessage(assignments_, selector_->objectives(), m.tick, m.t, objectivesMsg_);
  endpoint_.publish(net::kObjectivesChannel, objectivesMsg_);
}

void CoordinatorNode::publishKeyframe() {
  lastKeyframeTick_ = replica_.tick();
  for (map_tile_t& t : replica_.keyframe(keyframes_, options_.tileSize))
    endpoint_.publish(net::kMapTileChannel, t);
  ++keyframes_;
}

void CoordinatorNode::printSummary(bool interrupted) const {
  std::fprintf(stderr,
               "cov-coordinator: %s at tick %lld, %lld keyframes, map rms error %.6g, late "
               "deltas discarded %lld applied %lld missing %lld\n",
               interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
               static_cast<long long>(keyframes_), replica_.map().rmsError(),
               static_cast<long long>(replica_.lateDiscarded()),
               static_cast<long long>(replica_.lateApplied()),
               static_cast<long long>(replica_.missingDeltas()));
}

}  // namespace cov
