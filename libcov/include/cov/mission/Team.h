// How a scenario's team is built: which class each agent belongs to, its controller, the
// power setting's name and the steps between periodic events. One place for the in-process
// Mission, the LCM nodes and the log analysis, so that they build the same team.
#pragma once

#include <cov/mission/AgentController.h>
#include <cov/scenario/Scenario.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cov {

/// The class index of every agent, in team order: the classes in the scenario's order, each
/// giving AgentClass::size() consecutive agents. The order of Mission's agents, of
/// teamStarts() and of the nodes' agent ids.
std::vector<int> teamClasses(const Scenario& scenario);

/// An agent of class `c`: its shape and motion, and its power law, or `power` when set (a
/// comparison replaces every class's law).
AgentController makeAgentController(const AgentClass& c, const std::optional<PowerParams>& power);
/// Agent `id` of the team. @throw std::invalid_argument when id is not in the team.
AgentController makeAgentController(const Scenario& scenario, int id,
                                    const std::optional<PowerParams>& power);

/// The name of the team's power setting (powerSettingName): `power` when set, else the first
/// agent's law. @throw std::invalid_argument when the team has no agent.
std::string teamPowerName(const Scenario& scenario, const std::optional<PowerParams>& power);

/// Starts for a team: explicit ones where a class gives them, else uniform over D_x (cells
/// inside the mask) from a 64-bit Mersenne Twister seeded with `seed`. Same seed, same starts.
std::vector<Vec2> teamStarts(const Scenario& scenario, const Domain& domain, std::uint64_t seed);

/// Steps between events every `interval` time units (objective updates, keyframes, samples):
/// round(interval / dt), at least 1.
std::size_t stepsOf(double interval, double dt);
/// Steps between objective updates: stepsOf([objectives] period, dt).
std::size_t objectivePeriodSteps(const Scenario& scenario);

}  // namespace cov
