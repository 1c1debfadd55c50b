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
/// Start headings: 0 for a single integrator (it has none); a unicycle's from its class's
/// `headings` (wrapped to [−π, π]), else uniform in [−π, π) from a stream of its own (a 64-bit
/// Mersenne Twister seeded with seed ^ kHeadingStream), one draw per agent in team order
/// whether used or not, so that teamStarts' numbers and the other agents' do not change.
std::vector<double> teamHeadings(const Scenario& scenario, std::uint64_t seed);
/// The start poses: teamStarts with teamHeadings.
std::vector<Pose> teamPoses(const Scenario& scenario, const Domain& domain, std::uint64_t seed);
/// The headings' stream: the seed XOR this (the golden ratio's 64-bit fraction).
inline constexpr std::uint64_t kHeadingStream = 0x9E3779B97F4A7C15ULL;

/// Each agent's kinematics, in team order.
std::vector<Kinematics> teamKinematics(const Scenario& scenario);

/// Steps between events every `interval` time units (objective updates, keyframes, samples):
/// round(interval / dt), at least 1.
std::size_t stepsOf(double interval, double dt);
/// Steps between objective updates: stepsOf([objectives] period, dt).
std::size_t objectivePeriodSteps(const Scenario& scenario);

}  // namespace cov
