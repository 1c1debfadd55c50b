#pragma once

#include <cov/core/Types.h>
#include <cov/objectives/Objective.h>
#include <cov/util/Registry.h>

#include <string>
#include <vector>

namespace cov {

/// How objectives are handed to agents (Section III, docs/MODEL.md §6). Chosen by name from
/// ObjectiveParams::assignment.
enum class AssignmentRule {
  /// "error_closest", the paper's: objectives by error, highest first, each to the closest agent
  /// still free ("the areas with the higher error are assigned to the closest agent
  /// iteratively").
  kErrorClosest,
  /// "error_over_distance": repeatedly the (free agent, objective) pair with the largest
  /// error / distance. docs/MODEL.md §6: a lower steady error in the reference simulation.
  kErrorOverDistance,
};

/// The assignments a scenario names ([objectives] assignment).
const Registry<AssignmentRule>& assignmentRules();
/// The rule named `name` in assignmentRules().
/// @throw std::invalid_argument naming the value and the accepted names when it is unknown.
AssignmentRule assignmentRuleFromName(const std::string& name);
/// The name of a rule, as assignmentRuleFromName accepts it.
std::string assignmentRuleName(AssignmentRule rule);

/// Gives every agent one objective.
///
/// Both rules work in rounds: within a round an objective goes to one agent at most; when the
/// round ends with agents still free (more agents than objectives), a new round starts over all
/// the objectives for the free agents, until every agent has one. Ties go to the lower index
/// (objective order as given for equal errors, lower agent index for equal distances).
/// @param agents the agents' positions [units]
/// @param objectives the candidates; only position and error are read
/// @param[out] out resized to agents.size(); entry i is the index into `objectives` of agent i's
///             objective, or −1 for every agent when there is no objective
void assignObjectives(AssignmentRule rule, const std::vector<Vec2>& agents,
                      const std::vector<Objective>& objectives, std::vector<int>& out);
/// The same with the caller's buffer for the ranking, which keeps its capacity: a caller
/// that assigns at every update allocates nothing once it has grown.
void assignObjectives(AssignmentRule rule, const std::vector<Vec2>& agents,
                      const std::vector<Objective>& objectives, std::vector<int>& out,
                      std::vector<std::size_t>& scratch);

}  // namespace cov
