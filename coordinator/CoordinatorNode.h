#pragma once

#include <cov/net/Endpoint.h>
#include <cov/net/MapReplica.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ReplicaLifecycle.h>
#include <cov/objectives/ObjectiveSelector.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace cov {

/// cov-coordinator: the team's global strategy and its map keeper. Keeps a map from the same
/// deltas as the agents (MapReplica), runs the objective selector (Algorithm 1) on each
/// objective tick from the map and the poses of that tick and publishes the assignment
/// (objectives_t), and publishes the whole map as keyframe tiles every keyframeEvery time
/// units, from which a late process rebuilds its map.
class CoordinatorNode {
 public:
  CoordinatorNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  void poll();
  bool done() const { return done_; }
  double idleFor() const { return 0.05; }
  void finish(bool interrupted);

  const CoverageMap& map() const { return replica_.map(); }
  const net::Endpoint& endpoint() const { return endpoint_; }
  std::int64_t keyframes() const { return keyframes_; }

 private:
  void onTick(const tick_t& m);
  void onDelta(const coverage_delta_t& m);
  void onStatus(const status_t& m);
  void process();
  void publishObjectives(const tick_t& m);
  void publishKeyframe();
  void publishStatus(std::int8_t state);

  Scenario scenario_;
  net::NodeOptions options_;
  int agents_;
  std::size_t periodSteps_;
  std::size_t keyframeSteps_;
  net::Endpoint endpoint_;
  net::MessageLimits limits_;
  net::MapReplica replica_;
  std::unique_ptr<ObjectiveSelector> selector_;
  std::vector<ObjectiveAssignment> assignments_;
  std::vector<Vec2> positions_;
  std::deque<tick_t> ticks_;
  std::int64_t objectivesTick_{-1};
  std::int64_t keyframes_{0};
  std::int64_t lastKeyframeTick_{-1};
  net::ReplicaLifecycle life_{options_};  // heartbeat and end of the mission
  bool done_{false};
  net::DeadlineWatch deltaWait_;  // for the deltas of the step before a tick
  objectives_t objectivesMsg_;
};

}  // namespace cov
