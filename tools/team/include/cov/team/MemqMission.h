#pragma once

#include <cov/action/PowerLaw.h>
#include <cov/net/NodeOptions.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/RunCollector.h>

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cov {
class SimNode;
class CoordinatorNode;
class AgentNode;
}  // namespace cov

namespace cov::team {

/// The LCM node classes of one mission (SimNode, CoordinatorNode, one AgentNode per agent)
/// and a RunCollector, in this process over lcm::LCM("memq://"), single-threaded, lockstep,
/// stepped by the caller: step() dispatches every queued message, then polls each node. What
/// runMemqMission runs to the end; the fuzz drivers (tests/fuzz/) publish their inputs on the
/// same bus between steps.
class MemqTeam {
 public:
  /// @param power replaces every class's power law when set (as runMission's)
  /// @param sampleEvery time between the Λ distributions in the result [time units]
  /// @param key the team's key: every message sealed and checked (none: as without a key)
  MemqTeam(const Scenario& scenario, std::uint64_t seed, const std::optional<PowerParams>& power,
           double sampleEvery, std::shared_ptr<const net::TeamKey> key = nullptr);
  ~MemqTeam();
  MemqTeam(const MemqTeam&) = delete;
  MemqTeam& operator=(const MemqTeam&) = delete;

  /// Dispatches the queued messages (at most `maxMessages` when it is ≥ 0), then polls every
  /// node once. In lockstep a node answers in its handlers, so one unbounded step may run the
  /// whole mission. @return messages dispatched
  int step(int maxMessages = -1);
  /// cov-sim and the coordinator are done and every metrics sample is in.
  bool finished() const;
  /// After finished(): the agents' last steps (they answer the final tick), then the result.
  report::RunResult finish(double wallSeconds);

  lcm::LCM& lcm() { return lcm_; }
  const net::NodeOptions& options() const { return options_; }
  const SimNode& sim() const { return *sim_; }
  const CoordinatorNode& coordinator() const { return *coordinator_; }
  const std::vector<std::unique_ptr<AgentNode>>& agents() const { return agents_; }
  const RunCollector& collector() const { return *collector_; }

 private:
  lcm::LCM lcm_;
  net::NodeOptions options_;
  std::unique_ptr<RunCollector> collector_;
  std::unique_ptr<SimNode> sim_;
  std::unique_ptr<CoordinatorNode> coordinator_;
  std::vector<std::unique_ptr<AgentNode>> agents_;
};

/// One whole mission of a MemqTeam. The numbers equal the in-process Mission's for the same
/// seed (cov-run's runMission); the point is to run the node and message code without a
/// network. `cov-run --transport memq` calls it.
/// @throw std::runtime_error when the team stalls (a bug: memq loses nothing)
report::RunResult runMemqMission(const Scenario& scenario, std::uint64_t seed,
                                 const std::optional<PowerParams>& power, double sampleEvery);

}  // namespace cov::team
