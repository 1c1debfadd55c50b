#include <cov/objectives/Assignment.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace cov {
namespace {

Objective objectiveAt(double x, double y, double error) {
  Objective o;
  o.position = Vec2(x, y);
  o.error = error;
  return o;
}

// Two agents, three objectives on a line:
//   O0 at (11, 0) error 1, O1 at (20, 0) error 50, O2 at (0, 0) error 5; A0 at 12, A1 at 14.
struct LineLayout {
  std::vector<Vec2> agents{Vec2(12, 0), Vec2(14, 0)};
  std::vector<Objective> objectives{objectiveAt(11, 0, 1), objectiveAt(20, 0, 50),
                                    objectiveAt(0, 0, 5)};
};

TEST(Assignment, ErrorClosestGivesTheLargestErrorToTheClosestAgent) {
  // O1 (50) first: A1 (6 away) before A0 (8). Then O2 (5) to A0, the only one free; O0 unused.
  const LineLayout l;
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorClosest, l.agents, l.objectives, out);
  EXPECT_EQ(out, (std::vector<int>{2, 1}));
}

TEST(Assignment, ErrorOverDistanceTakesTheBestRatioFirst) {
  // Ratios: A1–O1 50/6 = 8.3 (best), A0–O1 6.25, A0–O0 1/1 = 1, A0–O2 5/12 = 0.42.
  // A1 takes O1, then A0 takes O0, not the larger but farther O2.
  const LineLayout l;
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorOverDistance, l.agents, l.objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 1}));
}

// Five agents, two objectives: O0 at (0, 0) error 10, O1 at (100, 0) error 20.
// Agents at x = 1, 2, 99, 50, 90.
struct CycleLayout {
  std::vector<Vec2> agents{Vec2(1, 0), Vec2(2, 0), Vec2(99, 0), Vec2(50, 0), Vec2(90, 0)};
  std::vector<Objective> objectives{objectiveAt(0, 0, 10), objectiveAt(100, 0, 20)};
};

TEST(Assignment, ErrorClosestCyclesWhenAgentsOutnumberObjectives) {
  // Round 1: O1 → A2 (1 away), O0 → A0 (1). Round 2: O1 → A4 (10), O0 → A1 (2).
  // Round 3: O1 → A3, the last (50 from both: O1 comes first).
  const CycleLayout l;
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorClosest, l.agents, l.objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 0, 1, 1, 1}));
}

TEST(Assignment, ErrorOverDistanceCyclesWhenAgentsOutnumberObjectives) {
  // Round 1: A2–O1 20/1, then O0 only: A0 10/1. Round 2: A1–O0 10/2 = 5, then O1 only:
  // A4 20/10 = 2 beats A3 20/50. Round 3: A3, O1 (0.4) over O0 (0.2).
  const CycleLayout l;
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorOverDistance, l.agents, l.objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 0, 1, 1, 1}));
}

TEST(Assignment, SecondRoundsDifferBetweenTheRules) {
  // O0 at (0, 0) error 100, O1 at (10, 0) error 10; agents at x = 1, 9.9, 9.5.
  const std::vector<Vec2> agents{Vec2(1, 0), Vec2(9.9, 0), Vec2(9.5, 0)};
  const std::vector<Objective> objectives{objectiveAt(0, 0, 100), objectiveAt(10, 0, 10)};
  std::vector<int> out;
  // error_over_distance, round 1: A0–O0 100/1, then O1: A1 10/0.1 = 100 over A2 10/0.5 = 20.
  // Round 2: A2 takes O1 (20) over O0 (100/9.5 = 10.5).
  assignObjectives(AssignmentRule::kErrorOverDistance, agents, objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 1, 1}));
  // error_closest: O0 → A0, O1 → A1 (0.1 away); round 2 starts from the top: O0 → A2.
  assignObjectives(AssignmentRule::kErrorClosest, agents, objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 1, 0}));
}

TEST(Assignment, AgentOnAnObjectiveRanksItFirst) {
  // Distance 0 is guarded: O0 under A0 gets error / 1e-9, a finite score, and no NaN from an
  // objective of zero error at zero distance.
  const std::vector<Vec2> agents{Vec2(5, 5), Vec2(100, 100)};
  const std::vector<Objective> objectives{objectiveAt(5, 5, 1), objectiveAt(6, 5, 1000),
                                          objectiveAt(100, 100, 0)};
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorOverDistance, agents, objectives, out);
  // A0–O0 1e9 first; then A1: O1 1000/134.4 = 7.4 over O2 0/1e-9 = 0.
  EXPECT_EQ(out, (std::vector<int>{0, 1}));
}

TEST(Assignment, EqualErrorsKeepTheGivenOrder) {
  // Same error: O0 is handed out first and takes the agent closest to it, even if that agent
  // is closer still to O1.
  const std::vector<Vec2> agents{Vec2(6, 0), Vec2(20, 0)};
  const std::vector<Objective> objectives{objectiveAt(0, 0, 7), objectiveAt(7, 0, 7)};
  std::vector<int> out;
  assignObjectives(AssignmentRule::kErrorClosest, agents, objectives, out);
  EXPECT_EQ(out, (std::vector<int>{0, 1}));
}

TEST(Assignment, NoObjectiveLeavesEveryAgentWithout) {
  std::vector<int> out{3, 4};
  assignObjectives(AssignmentRule::kErrorClosest, {Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}, {}, out);
  EXPECT_EQ(out, (std::vector<int>{-1, -1, -1}));
  assignObjectives(AssignmentRule::kErrorOverDistance, {}, {objectiveAt(0, 0, 1)}, out);
  EXPECT_TRUE(out.empty());
}

TEST(AssignmentRule, NamesRoundTrip) {
  for (const std::string& name : assignmentRules().names()) {
    EXPECT_EQ(assignmentRuleName(assignmentRuleFromName(name)), name);
  }
  EXPECT_EQ(assignmentRuleFromName("error_closest"), AssignmentRule::kErrorClosest);
  EXPECT_EQ(assignmentRuleFromName("error_over_distance"), AssignmentRule::kErrorOverDistance);
}

TEST(AssignmentRule, UnknownNameThrowsNamingTheValueAndTheChoices) {
  try {
    assignmentRuleFromName("Error_Closest");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"Error_Closest\""), std::string::npos) << what;
    EXPECT_NE(what.find("error_closest"), std::string::npos) << what;
    EXPECT_NE(what.find("error_over_distance"), std::string::npos) << what;
  }
}

TEST(Assignment, ErrorClosestBreaksTiesOfErrorByObjectiveOrder) {
  // One agent, two objectives of equal error: the first listed wins, wherever the agent is.
  std::vector<int> out;
  std::vector<std::size_t> scratch;
  const std::vector<Objective> tied{objectiveAt(0, 0, 9), objectiveAt(5, 0, 9),
                                    objectiveAt(9, 0, 1)};
  assignObjectives(AssignmentRule::kErrorClosest, {Vec2(5, 0)}, tied, out, scratch);
  EXPECT_EQ(out, (std::vector<int>{0}));
  // A NaN error ranks as the sort ranks it; every agent still gets an objective.
  const std::vector<Objective> nan{objectiveAt(0, 0, std::nan("")), objectiveAt(5, 0, 3),
                                   objectiveAt(9, 0, 4)};
  assignObjectives(AssignmentRule::kErrorClosest, {Vec2(5, 0), Vec2(9, 0)}, nan, out, scratch);
  EXPECT_GE(out[0], 0);
  EXPECT_GE(out[1], 0);
  EXPECT_NE(out[0], out[1]);
}

TEST(Assignment, ErrorClosestRanksOnlyWhatOneRoundUsesAsAFullSortWould) {
  // The rule written out with a full stable sort, against the library's, on many objectives
  // with many equal errors and fewer agents (one round), then more agents (several rounds).
  const auto reference = [](const std::vector<Vec2>& agents, const std::vector<Objective>& objs) {
    std::vector<std::size_t> order(objs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return objs[a].error > objs[b].error; });
    std::vector<int> out(agents.size(), -1);
    std::size_t left = agents.size();
    while (left > 0) {
      for (const std::size_t j : order) {
        if (left == 0) break;
        int best = -1;
        double bestD2 = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < agents.size(); ++i) {
          const double d2 = (agents[i] - objs[j].position).squaredNorm();
          if (out[i] < 0 && (d2 < bestD2 || best < 0)) {
            bestD2 = d2;
            best = static_cast<int>(i);
          }
        }
        out[static_cast<std::size_t>(best)] = static_cast<int>(j);
        --left;
      }
    }
    return out;
  };
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 99), error(1, 6);
  std::vector<int> out;
  std::vector<std::size_t> scratch;
  for (const std::size_t agents : {1u, 6u, 13u, 80u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Objective> objs;
      for (int j = 0; j < 40; ++j) objs.push_back(objectiveAt(coord(rng), coord(rng), error(rng)));
      std::vector<Vec2> a;
      for (std::size_t i = 0; i < agents; ++i) a.emplace_back(coord(rng), coord(rng));
      assignObjectives(AssignmentRule::kErrorClosest, a, objs, out, scratch);
      ASSERT_EQ(out, reference(a, objs)) << agents << " agents, trial " << trial;
    }
  }
}

}  // namespace
}  // namespace cov
