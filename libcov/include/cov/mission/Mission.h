#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/metrics/Metrics.h>
#include <cov/mission/AgentController.h>
#include <cov/mission/Team.h>
#include <cov/mission/TeamSafety.h>
#include <cov/objectives/ObjectiveSelector.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace cov {

/// A whole team stepped in-process from a scenario: every agent's power, motion and deposit,
/// the map, the objectives at their period, and the metrics. Deterministic for a seed.
class Mission {
 public:
  struct Options {
    std::optional<std::uint64_t> seed;  //!< replaces the scenario's seed
    std::optional<PowerParams> power;   //!< replaces every class's power law (a comparison)
  };

  explicit Mission(const Scenario& scenario, const Options& options = {});
  /// The same, on a domain already built from the scenario (Monte Carlo runs share one).
  Mission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
          const Options& options = {});

  /// Advances every agent, the map and the metrics by one dt (to the exact time t0 + k·dt);
  /// objectives are recomputed
  /// first when the step starts on their period. Costs O(N·πR²/h²) plus, on an objective
  /// step, the selector's update; nothing allocates after the first step.
  void step();
  /// Steps until the scenario's duration.
  void run();
  bool done() const { return stepIndex_ >= totalSteps_; }

  double time() const { return map_.time(); }
  std::size_t stepIndex() const { return stepIndex_; }
  std::size_t totalSteps() const { return totalSteps_; }
  double dt() const { return dt_; }
  std::uint64_t seed() const { return seed_; }

  const Scenario& scenario() const { return scenario_; }
  const CoverageMap& map() const { return map_; }
  /// The controlled points z, where each footprint is centred (docs/MODEL.md §8): the
  /// positions for a single integrator.
  const std::vector<Vec2>& positions() const { return positions_; }
  /// Each agent's pose: its body's point p and heading θ.
  const std::vector<Pose>& poses() const { return poses_; }
  const std::vector<AgentController>& agents() const { return agents_; }
  const std::vector<ObjectiveAssignment>& assignments() const { return assignments_; }
  const ObjectiveSelector& selector() const { return *selector_; }
  const MetricsTracker& metrics() const { return metrics_; }
  /// Distance travelled by each agent's body so far [units].
  const std::vector<double>& pathLengths() const { return pathLengths_; }
  /// Agent-steps that ended with a body overlapping an occupied cell (docs/MODEL.md §10):
  /// the wall guard keeps it 0.
  long long obstacleIncursions() const { return obstacleIncursions_; }
  /// The class index of each agent.
  const std::vector<int>& agentClass() const { return classOf_; }
  /// The power law's name of the mission ("variable", or a constant such as "500").
  std::string powerName() const;
  /// The smallest distance between the centres of any two agents so far, the starts included
  /// (+infinity for one agent) [units]. Measured on every mission, O(N²) a step.
  double minSeparation() const { return minSeparation_; }
  /// Agent-steps in which the safety filter changed a command (0 without [safety]).
  std::int64_t avoidanceActiveSteps() const { return avoidanceActive_; }

 private:
  Scenario scenario_;
  double dt_;
  std::size_t totalSteps_;
  std::size_t objectivePeriodSteps_;
  std::uint64_t seed_;
  CoverageMap map_;
  std::vector<AgentController> agents_;
  std::vector<int> classOf_;
  std::vector<Pose> poses_;
  std::vector<Vec2> positions_;  // z of each pose
  std::vector<double> pathLengths_;
  std::unique_ptr<ObjectiveSelector> selector_;
  std::vector<ObjectiveAssignment> assignments_;
  MetricsTracker metrics_;
  long long obstacleIncursions_{0};
  std::size_t stepIndex_{0};
  double startTime_{0.0};
  std::optional<TeamSafety> safety_;  // stage 2 of the step, with [safety] only
  double minSeparation_;
  std::int64_t avoidanceActive_{0};
};

}  // namespace cov
