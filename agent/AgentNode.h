#pragma once

#include <cov/mission/AgentController.h>
#include <cov/net/ReplicaNode.h>
#include <cov/objectives/Objective.h>

#include <cstdint>

namespace cov {

/// cov-agent --id i: one robot's controller. Keeps its own map (ReplicaNode: decay, its own
/// deposits, the others' deltas); on each tick computes K_i and u_i from its map, its pose and
/// its objective (AgentController, the code Mission runs) and publishes the command and the
/// deposit. Lockstep: before step k it has applied every deposit of step k-1 and, on an
/// objective tick, it waits for the coordinator's objectives of k. An agent whose first tick
/// is not 0 started late, and one that lost deltas has a wrong map: it rebuilds its map from
/// the coordinator's next keyframe.
class AgentNode final : public net::ReplicaNode {
 public:
  AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  int id() const { return id_; }
  std::int64_t decisions() const { return decisions_; }
  double depositedTotal() const { return deposited_; }  //!< Σ of its deposits' increments
  /// Times it found its map wrong (lost deltas) and rebuilt it from a keyframe.
  std::int64_t resyncs() const { return resyncs_; }

 private:
  void onObjectives(const objectives_t& m);
  void onTile(const map_tile_t& m);
  void onFirstTick(const tick_t& m) override;
  bool onLoss(const tick_t& m) override;
  bool onStep(const tick_t& m) override;
  void printSummary(bool interrupted) const override;
  void decide(const tick_t& m);

  int id_;
  double dt_;
  std::size_t periodSteps_;
  AgentController controller_;
  std::int64_t decidedTick_{-1};
  std::int64_t objectivesTick_{-1};
  ObjectiveAssignment assignment_;  // from the coordinator's last objectives
  bool lateStart_{false};
  double firstTickTime_{0.0};
  std::int64_t keyframeNotBefore_;  // [µs] a keyframe older may miss deltas we never saw
  std::int64_t resyncs_{0};
  net::DeadlineWatch objectivesWait_;  // for the objectives of a tick
  std::int64_t decisions_{0};
  double deposited_{0.0};
  coverage_delta_t deltaMsg_;
  command_t commandMsg_;
};

}  // namespace cov
