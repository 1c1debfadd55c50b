#pragma once

#include <cov/mission/AgentController.h>
#include <cov/mission/TeamSafety.h>
#include <cov/net/ReplicaNode.h>
#include <cov/objectives/Objective.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace cov {

/// cov-agent --id i: one robot's controller. Keeps its own map (ReplicaNode: decay, its own
/// deposits, the others' deltas); on each tick computes K_i and u_i from its map, its pose and
/// its objective (AgentController, the code Mission runs) and publishes the command and the
/// deposit. Lockstep: before step k it has applied every deposit of step k-1 and, on an
/// objective tick, it waits for the coordinator's objectives of k. An agent whose first tick
/// is not 0 started late (or was restarted), and one that lost deltas has a wrong map: it asks
/// the coordinator for a keyframe and rebuilds its map from it. On each objective tick it also
/// runs Algorithm 1 on its own map (the coordinator's selector, in the same steps): while the
/// coordinator is gone it heads for that choice (docs/ARCHITECTURE.md "Restarts").
class AgentNode final : public net::ReplicaNode {
 public:
  AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  int id() const { return id_; }
  std::int64_t decisions() const { return decisions_; }
  double depositedTotal() const { return deposited_; }  //!< Σ of its deposits' increments
  /// Times it found its map wrong (lost deltas) and rebuilt it from a keyframe.
  std::int64_t resyncs() const { return resyncs_; }
  /// Objective ticks at which both its own choice and the coordinator's were there, and at
  /// which they sent it to the same point.
  std::int64_t localCompared() const { return localCompared_; }
  std::int64_t localAgreed() const { return localAgreed_; }
  /// Objective ticks decided with its own choice (the coordinator gone).
  std::int64_t localUsed() const { return localUsed_; }
  /// Zero commands sent because its own pose was older than --pose-timeout (realtime).
  std::int64_t stopCommands() const { return stopCommands_; }

 private:
  void onObjectives(const objectives_t& m);
  void onFirstTick(const tick_t& m) override;
  bool onLoss(const tick_t& m) override;
  bool onStep(const tick_t& m) override;
  void printSummary(bool interrupted) const override;
  int keyframeSource() override { return -1; }  // the coordinator's map
  void onRepeatedTick(const tick_t& m) override;
  void onPoll(double now) override;
  void answerRepair(const repair_t& m) override;
  void decide(const tick_t& m);
  /// How much older its own pose is than tick m [wall s]: 0 but for a stale measured pose.
  double poseLag(const tick_t& m) const;
  void chooseLocally(const tick_t& m);
  void compareLocal();

  int id_;
  double dt_;
  std::size_t periodSteps_;
  AgentController controller_;
  std::int64_t decidedTick_{-1};
  std::int64_t objectivesTick_{-1};
  ObjectiveAssignment assignment_;    // from the coordinator's last objectives, or our own
  ObjectiveAssignment coordinators_;  // the coordinator's for objectivesTick_
  bool lateStart_{false};
  std::int64_t resyncs_{0};
  net::DeadlineWatch objectivesWait_;  // for the objectives of a tick
  std::int64_t decisions_{0};
  std::int64_t avoidanceActive_{0};  // decisions the safety filter changed
  double deposited_{0.0};
  coverage_delta_t deltaMsg_;
  command_t commandMsg_;
  command_t stopMsg_;          // the zero command of a stale pose
  double stopSentAt_{-1e300};  // [s, steady]
  bool stopSaid_{false};
  std::int64_t stopCommands_{0};
  // Algorithm 1 on our own map, on every objective tick (docs/ARCHITECTURE.md "Restarts").
  std::unique_ptr<ObjectiveSelector> selector_;
  std::vector<ObjectiveAssignment> localAssignments_;
  std::vector<Kinematics> kinematics_;  // each agent's, for its controlled point
  std::vector<Vec2> positions_;
  std::optional<TeamSafety> safety_;  // stage 2 of the step, with [safety] only
  std::int64_t localTick_{-1};
  std::int64_t comparedTick_{-1};
  std::int64_t localCompared_{0};
  std::int64_t localAgreed_{0};
  std::int64_t localUsed_{0};
  bool coordinatorGoneSaid_{false};
  net::MessageRing<coverage_delta_t> sent_;  // its own recent deltas, to answer repairs
};

}  // namespace cov
