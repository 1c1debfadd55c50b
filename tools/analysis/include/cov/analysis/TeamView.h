#pragma once

#include <cov/metrics/Metrics.h>
#include <cov/net/MapReplica.h>
#include <cov/objectives/Objective.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace cov::analysis {

/// What the team knew of one agent at the map's time.
struct AgentView {
  bool seen{false};       //!< a pose, a command or a delta of it has arrived
  bool poseKnown{false};  //!< position from cov-sim's tick_t (else: centre of its last delta)
  Vec2 position{0, 0};    //!< [units]
  double radius{0.0};     //!< R of its class [units]
  double power{0.0};      //!< K of its last command
  Vec2 u{0, 0};           //!< its last command [units/time]
  int objectiveId{-1};
  std::optional<Vec2> objectivePoint;
  double pathLength{0.0};  //!< [units]
};

/// The mission as the team saw it, rebuilt from the messages alone: the coverage map from the
/// agents' deltas (a net::MapReplica, lockstep order: decay, then the deltas of a step in
/// increasing agent id, which is cov-sim's and Mission's order, so in lockstep the map equals
/// the true map bit for bit), ê and ē from that map (MetricsTracker), K from the commands,
/// the objectives from the coordinator. Works without cov-sim: a step is complete when every
/// agent's delta has come (or, with cov-sim's tick_t in the log, every contributor's), or when
/// deltas `lagSteps` newer have come (lost or late deltas).
class TeamView {
 public:
  /// @param sampleEvery Λ distribution every this many time units (and at the end)
  TeamView(const Scenario& scenario, double sampleEvery, int lagSteps = 50);

  void onTick(const tick_t& m);
  void onCommand(const command_t& m);
  void onDelta(const coverage_delta_t& m);
  void onObjectives(const objectives_t& m);
  void onTile(const map_tile_t& m);
  /// The log (or the live mission) ended: applies the steps that later data shows are over.
  void finish();

  /// Called each time the map has moved one step (the view is at its new time).
  std::function<void(const TeamView&)> onStep;

  bool synced() const { return replica_.synced(); }
  std::int64_t tick() const { return replica_.tick(); }
  std::int64_t totalTicks() const { return total_; }
  bool ended() const { return replica_.tick() >= total_; }
  const CoverageMap& map() const { return replica_.map(); }
  const std::vector<AgentView>& agents() const { return agents_; }
  const std::vector<Objective>& objectives() const { return objectives_; }
  /// Whether cov-sim's tick_t was seen (poses and contributors known).
  bool simSeen() const { return simSeen_; }
  std::int64_t missingDeltas() const { return replica_.missingDeltas(); }
  std::int64_t lateDeltas() const { return replica_.lateDiscarded(); }
  /// The tick the view started at (0, or the keyframe it synced from); -1 before.
  std::int64_t firstTick() const { return firstTick_; }

  /// ê, ē, mean K and objectives per step as the team saw them, for the report writers.
  report::RunResult result(std::uint64_t seed, const std::string& power) const;

 private:
  void startTracking();
  void tryAdvance(bool atEnd);
  std::optional<std::vector<int>> contributors(std::int64_t k, bool force) const;
  void step(std::int64_t k, const std::vector<int>& contributors);

  std::vector<Kinematics> kinematics_;  // each agent's: its footprint centre and path
  double dt_;
  std::int64_t total_;
  std::int64_t sampleSteps_;
  std::int64_t lag_;
  net::MapReplica replica_;
  MetricsTracker tracker_;
  std::vector<report::DistributionSample> distribution_;
  std::int64_t firstTick_{-1};
  bool simSeen_{false};
  std::int64_t maxDeltaTick_{-1};
  std::map<std::int64_t, std::set<int>> have_;                 // tick -> agents with a delta
  std::map<std::int64_t, std::vector<int>> tickContributors_;  // tick k+1 -> contributors of k
  std::map<std::int64_t, std::vector<pose_t>> poses_;          // tick -> poses
  std::map<std::int64_t, std::map<int, command_t>> commands_;  // tick -> agent -> command
  std::map<std::int64_t, objectives_t> objectivesByTick_;
  std::vector<AgentView> agents_;
  std::vector<Objective> objectives_;
  int objectiveCount_{0};
};

}  // namespace cov::analysis
