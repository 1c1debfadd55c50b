#include <cov/objectives/Assignment.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace cov {

namespace {

// Distances below this count as this when the error is divided by them [units]: an agent that
// stands on an objective ranks it very high, not infinitely.
constexpr double kAssignmentMinDistance = 1e-9;

// The paper's rule (Section III, docs/MODEL.md §6): objectives by error, highest first, each to
// the closest agent still free; cycle from the top while agents are left.
//
// Only the first min(agents, objectives) of the order are used when there are at least as
// many objectives as agents (one round), so only those are ranked: kept sorted by insertion,
// O(objectives·agents) with no allocation once `order` has grown, against a sort of every
// objective. The order is that of a stable sort by decreasing error (ties by index); with
// more agents than objectives, or a NaN error (no order to select by), everything is sorted.
void assignErrorClosest(const std::vector<Vec2>& agents, const std::vector<Objective>& objectives,
                        std::vector<int>& out, std::vector<std::size_t>& order) {
  const std::size_t n = objectives.size();
  const bool nan = std::any_of(objectives.begin(), objectives.end(),
                               [](const Objective& o) { return std::isnan(o.error); });
  if (agents.size() >= n || nan) {
    order.resize(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Stable, so that equal errors keep the caller's order (deterministic runs).
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return objectives[a].error > objectives[b].error;
    });
  } else {
    const std::size_t k = agents.size();
    order.clear();
    for (std::size_t j = 0; j < n; ++j) {
      const double e = objectives[j].error;
      if (order.size() == k && !(e > objectives[order.back()].error)) continue;
      // After every entry of error ≥ e: j is the highest index so far.
      std::size_t at = order.size();
      while (at > 0 && objectives[order[at - 1]].error < e) --at;
      if (order.size() < k) order.push_back(j);
      std::copy_backward(order.begin() + static_cast<std::ptrdiff_t>(at), order.end() - 1,
                         order.end());
      order[at] = j;
    }
  }

  std::size_t freeAgents = agents.size();
  while (freeAgents > 0) {
    // One round: every objective once, at most.
    for (const std::size_t j : order) {
      if (freeAgents == 0) break;
      int best = -1;
      double bestD2 = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (out[i] >= 0) continue;
        double d2 = (agents[i] - objectives[j].position).squaredNorm();
        // A NaN position ranks last but still gets an objective rather than none.
        if (std::isnan(d2)) d2 = std::numeric_limits<double>::infinity();
        if (d2 < bestD2 || best < 0) {
          bestD2 = d2;
          best = static_cast<int>(i);
        }
      }
      out[static_cast<std::size_t>(best)] = static_cast<int>(j);
      --freeAgents;
    }
  }
}

// The pair (free agent, objective not yet taken this round) of largest error / distance, until
// every agent has one; a new round frees the objectives again.
void assignErrorOverDistance(const std::vector<Vec2>& agents,
                             const std::vector<Objective>& objectives, std::vector<int>& out) {
  std::vector<char> taken(objectives.size(), 0);
  std::size_t takenThisRound = 0;
  std::size_t freeAgents = agents.size();
  while (freeAgents > 0) {
    if (takenThisRound == objectives.size()) {
      std::fill(taken.begin(), taken.end(), 0);
      takenThisRound = 0;
    }
    int bestAgent = -1;
    int bestObjective = -1;
    double bestScore = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (out[i] >= 0) continue;
      for (std::size_t j = 0; j < objectives.size(); ++j) {
        if (taken[j]) continue;
        const double d =
            std::max((agents[i] - objectives[j].position).norm(), kAssignmentMinDistance);
        double score = objectives[j].error / d;
        // A NaN position ranks last but still gets an objective rather than none.
        if (std::isnan(score)) score = -std::numeric_limits<double>::infinity();
        if (score > bestScore || bestAgent < 0) {
          bestScore = score;
          bestAgent = static_cast<int>(i);
          bestObjective = static_cast<int>(j);
        }
      }
    }
    out[static_cast<std::size_t>(bestAgent)] = bestObjective;
    taken[static_cast<std::size_t>(bestObjective)] = 1;
    ++takenThisRound;
    --freeAgents;
  }
}

}  // namespace

const Registry<AssignmentRule>& assignmentRules() {
  static const Registry<AssignmentRule> rules(
      "assignment",
      {{"error_closest", "by error, highest first, each to the closest free agent (the paper's)",
        AssignmentRule::kErrorClosest},
       {"error_over_distance",
        "repeatedly the (free agent, objective) pair of largest error / distance",
        AssignmentRule::kErrorOverDistance}});
  return rules;
}

AssignmentRule assignmentRuleFromName(const std::string& name) {
  return assignmentRules().at(name).make;
}

std::string assignmentRuleName(AssignmentRule rule) {
  for (const Strategy<AssignmentRule>& s : assignmentRules().strategies())
    if (s.make == rule) return s.name;
  throw std::invalid_argument("assignmentRuleName(): unknown rule " +
                              std::to_string(static_cast<int>(rule)));
}

void assignObjectives(AssignmentRule rule, const std::vector<Vec2>& agents,
                      const std::vector<Objective>& objectives, std::vector<int>& out) {
  std::vector<std::size_t> scratch;
  assignObjectives(rule, agents, objectives, out, scratch);
}

void assignObjectives(AssignmentRule rule, const std::vector<Vec2>& agents,
                      const std::vector<Objective>& objectives, std::vector<int>& out,
                      std::vector<std::size_t>& scratch) {
  out.assign(agents.size(), -1);
  if (objectives.empty() || agents.empty()) return;
  switch (rule) {
    case AssignmentRule::kErrorClosest:
      assignErrorClosest(agents, objectives, out, scratch);
      return;
    case AssignmentRule::kErrorOverDistance:
      assignErrorOverDistance(agents, objectives, out);
      return;
  }
}

}  // namespace cov
