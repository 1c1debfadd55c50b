#include "CoordinatorNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>

#include <algorithm>
#include <cstdio>

namespace cov {

CoordinatorNode::CoordinatorNode(lcm::LCM& lcm, const Scenario& scenario,
                                 const net::NodeOptions& options)
    : scenario_(scenario),
      options_(options),
      agents_(scenario.agentCount()),
      periodSteps_(objectivePeriodSteps(scenario)),
      keyframeSteps_(stepsOf(options.keyframeEvery, scenario.dt)),
      endpoint_(lcm, options.mission, net::kCoordinatorName, options.queueCapacity),
      replica_(scenario.buildDomain(), scenario.A, scenario.B, scenario.dt, scenario.agentCount(),
               options.mode),
      selector_(makeObjectiveSelector(scenario.objectives)),
      assignments_(static_cast<std::size_t>(scenario.agentCount())),
      positions_(static_cast<std::size_t>(scenario.agentCount()), Vec2(0, 0)) {
  limits_ = {agents_, replica_.map().domain().sizeX(), replica_.map().domain().sizeY()};
  endpoint_.subscribe<tick_t>(net::kTickChannel, &CoordinatorNode::onTick, this,
                              [this](const tick_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<coverage_delta_t>(
      net::kDeltaChannel, &CoordinatorNode::onDelta, this,
      [this](const coverage_delta_t& m) { return net::isValid(m, limits_); });
  endpoint_.subscribe<status_t>(net::kStatusChannel, &CoordinatorNode::onStatus, this,
                                [this](const status_t& m) { return net::isValid(m, limits_); });
  // A restarted coordinator has no keyframe to learn from: it starts from the first tick it
  // sees with an empty map (documented limitation; the agents keep theirs).
}

void CoordinatorNode::onTick(const tick_t& m) {
  if (!life_.isStarted()) {
    life_.started();
    if (m.tick != 0)
      std::fprintf(stderr, "cov-coordinator: warning: started at tick %lld, map from empty\n",
                   static_cast<long long>(m.tick));
    replica_.startEmpty();
  }
  ticks_.push_back(m);
  process();
}

void CoordinatorNode::onDelta(const coverage_delta_t& m) {
  replica_.addDelta(m);
  if (life_.ended())
    replica_.applyDue();
  else
    process();
}

void CoordinatorNode::onStatus(const status_t& m) {
  if (m.process == "cov-sim" && (m.state == status_t::DONE || m.state == status_t::STOPPED))
    life_.end(net::nowSeconds());
}

void CoordinatorNode::process() {
  while (!ticks_.empty()) {
    const tick_t& m = ticks_.front();
    if (m.tick < replica_.tick()) {
      ticks_.pop_front();
      continue;
    }
    // Lockstep: wait for the previous step's deltas, at most the deadline (then the delta
    // was lost on the bus: go on without it, counted).
    if (!replica_.advanceTo(m, life_.forcingEnd() || deltaWait_.expired(m.tick, net::nowSeconds(),
                                                                        options_.deadline)))
      return;
    const auto k = static_cast<std::size_t>(m.tick);
    if (m.tick >= m.total_ticks) {
      if (m.tick > lastKeyframeTick_) publishKeyframe();  // the final map, for logs and checks
      ticks_.clear();
      life_.end(net::nowSeconds());
      return;
    }
    if (k % periodSteps_ == 0 && m.tick > objectivesTick_) publishObjectives(m);
    if (k % keyframeSteps_ == 0 && m.tick > lastKeyframeTick_) publishKeyframe();
    ticks_.pop_front();
  }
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

void CoordinatorNode::poll() {
  const double now = net::nowSeconds();
  if (!ticks_.empty() && !life_.ended()) process();  // a wait may have run out
  if (life_.heartbeatDue(now))
    publishStatus(life_.isStarted() ? status_t::RUNNING : status_t::READY);
  const bool atEnd = replica_.tick() >= static_cast<std::int64_t>(scenario_.steps());
  if (life_.finish(
          now, atEnd, [this] { process(); }, [this] { replica_.applyDue(); }))
    done_ = true;
}

void CoordinatorNode::publishStatus(std::int8_t state) {
  endpoint_.publishStatus("cov-coordinator", -1, state, replica_.tick());
  life_.heartbeatSent(net::nowSeconds());
}

void CoordinatorNode::finish(bool interrupted) {
  publishStatus(interrupted ? status_t::STOPPED : status_t::DONE);
  if (!options_.dumpMap.empty()) net::writeMapFile(options_.dumpMap, replica_.map());
  std::fprintf(stderr,
               "cov-coordinator: %s at tick %lld, %lld keyframes, map rms error %.6g, late "
               "deltas discarded %lld applied %lld missing %lld\n",
               interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
               static_cast<long long>(keyframes_), replica_.map().rmsError(),
               static_cast<long long>(replica_.lateDiscarded()),
               static_cast<long long>(replica_.lateApplied()),
               static_cast<long long>(replica_.missingDeltas()));
  std::fprintf(stderr, "cov-coordinator: counters: %s\n", endpoint_.counters().line().c_str());
}

}  // namespace cov
