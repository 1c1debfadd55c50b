#pragma once

#include <cov/net/ReplicaNode.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace cov {

/// cov-coordinator: the team's global strategy and its map keeper. Keeps a map from the same
/// deltas as the agents (ReplicaNode), runs the objective selector (Algorithm 1) on each
/// objective tick from the map and the poses of that tick and publishes the assignment
/// (objectives_t), and publishes the whole map as keyframe tiles every keyframeEvery time
/// units and when asked, from which a late process rebuilds its map. Started after tick 0 (a
/// restart), it rebuilds its own map from an agent's (docs/ARCHITECTURE.md "Restarts").
class CoordinatorNode final : public net::ReplicaNode {
 public:
  CoordinatorNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  std::int64_t keyframes() const { return keyframesPublished(); }
  std::int64_t objectivesPublished() const { return objectivesPublished_; }

 private:
  void onFirstTick(const tick_t& m) override;
  bool onStep(const tick_t& m) override;
  void onLastTick(const tick_t& m) override;
  void printSummary(bool interrupted) const override;
  int keyframeSource() override;
  void onRepeatedTick(const tick_t& m) override;
  void onDeltaHeard(const coverage_delta_t& m) override;
  void answerRepair(const repair_t& m) override;
  void publishObjectives(const tick_t& m);
  void publishPeriodicKeyframe();

  std::size_t periodSteps_;
  std::size_t keyframeSteps_;
  std::unique_ptr<ObjectiveSelector> selector_;
  std::vector<ObjectiveAssignment> assignments_;
  std::vector<Kinematics> kinematics_;  // each agent's, for its controlled point
  std::vector<Vec2> positions_;
  std::int64_t objectivesTick_{-1};
  std::int64_t objectivesPublished_{0};
  std::int64_t lastKeyframeTick_{-1};
  std::int64_t firstTick_{-1};
  int askedAgent_{-1};  // the last agent asked for its map
  objectives_t objectivesMsg_;
  net::MessageRing<coverage_delta_t> heard_;  // every agent's recent deltas, to answer repairs
  std::vector<double> lastHeard_;             // [s, steady] each agent's last delta
};

}  // namespace cov
