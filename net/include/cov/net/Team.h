#pragma once

#include <cov/mission/AgentController.h>
#include <cov/scenario/Scenario.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cov::net {

/// The class index of every agent, in team order (the order of Mission and teamStarts).
std::vector<int> teamClasses(const Scenario& scenario);

/// Agent `id`'s controller, as Mission builds it.
AgentController makeAgentController(const Scenario& scenario, int id,
                                    const std::optional<PowerParams>& power);

/// Steps between objective updates, as Mission computes them.
std::size_t objectivePeriodSteps(const Scenario& scenario);

/// Steps between a time interval's events (keyframes, samples), at least 1.
std::size_t stepsOf(double interval, double dt);

/// The power law's name of the mission, as Mission::powerName().
std::string powerName(const Scenario& scenario, const std::optional<PowerParams>& power);

/// Process names on the bus.
std::string agentName(int id);  //!< "cov-agent-<id>"
inline constexpr const char* kSimName = "cov-sim";
inline constexpr const char* kCoordinatorName = "cov-coordinator";
inline constexpr const char* kLaunchName = "cov-launch";

}  // namespace cov::net
