#pragma once

#include <cov/mission/AgentController.h>
#include <cov/net/Endpoint.h>
#include <cov/net/MapReplica.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ReplicaLifecycle.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace cov {

/// cov-agent --id i: one robot's controller. Keeps its own map (MapReplica: decay, its own
/// deposits, the others' deltas); on each tick computes K_i and u_i from its map, its pose and
/// its objective (AgentController, the code Mission runs) and publishes the command and the
/// deposit. Lockstep: before step k it has applied every deposit of step k-1 and, on an
/// objective tick, it waits for the coordinator's objectives of k. An agent whose first tick
/// is not 0 started late: it rebuilds its map from the coordinator's next keyframe.
class AgentNode {
 public:
  AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  void poll();
  bool done() const { return done_; }
  double idleFor() const { return 0.05; }
  /// Publishes the final status, writes the map when asked, prints the counters.
  void finish(bool interrupted);

  int id() const { return id_; }
  const CoverageMap& map() const { return replica_.map(); }
  const net::Endpoint& endpoint() const { return endpoint_; }
  std::int64_t decisions() const { return decisions_; }
  double depositedTotal() const { return deposited_; }  //!< Σ of its deposits' increments

 private:
  void onTick(const tick_t& m);
  void onDelta(const coverage_delta_t& m);
  void onObjectives(const objectives_t& m);
  void onTile(const map_tile_t& m);
  void onStatus(const status_t& m);
  void process();
  void decide(const tick_t& m);
  void publishStatus(std::int8_t state);

  Scenario scenario_;
  net::NodeOptions options_;
  int id_;
  int agents_;
  double dt_;
  std::size_t periodSteps_;
  net::Endpoint endpoint_;
  net::MessageLimits limits_;
  net::MapReplica replica_;
  AgentController controller_;
  std::deque<tick_t> ticks_;
  std::int64_t decidedTick_{-1};
  std::int64_t objectivesTick_{-1};
  ObjectiveAssignment assignment_;        // from the coordinator's last objectives
  net::ReplicaLifecycle life_{options_};  // heartbeat and end of the mission
  bool lateStart_{false};
  double firstTickTime_{0.0};
  std::int64_t keyframeNotBefore_;  // [µs] a keyframe older may miss deltas we never saw
  std::int64_t resyncs_{0};
  bool done_{false};
  net::DeadlineWatch deltaWait_;       // for the deltas of the step before a tick
  net::DeadlineWatch objectivesWait_;  // for the objectives of a tick
  std::int64_t decisions_{0};
  double deposited_{0.0};
  coverage_delta_t deltaMsg_;
  command_t commandMsg_;
};

}  // namespace cov
