#include <cov/mission/Mission.h>
#include <cov/mission/Team.h>
#include <gtest/gtest.h>
#include <helpers/Scenarios.h>

#include <cmath>
#include <vector>

namespace cov {
namespace {

// The paper team (6 quadratic agents of R = 10) and 2 lawn mowers (disk, R = 5) given by
// their starts, with a count of 0 that the starts override.
Scenario twoClassTeam() {
  Scenario sc = test::paperScenario(50.0, 5.0);
  AgentClass mower;
  mower.name = "mower";
  mower.shape = "disk";
  mower.motion.radius = 5.0;
  mower.starts = {Vec2(10, 10), Vec2(90, 90)};
  mower.power.law = "constant";
  mower.power.k = 250.0;
  sc.classes.push_back(mower);
  return sc;
}

TEST(Team, AgentsFollowTheClassesInOrder) {
  const Scenario sc = twoClassTeam();
  EXPECT_EQ(teamClasses(sc), (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1}));
  EXPECT_EQ(sc.agentCount(), 8);
  const auto starts = teamStarts(sc, *sc.buildDomain(), 3);
  ASSERT_EQ(starts.size(), 8u);
  EXPECT_EQ(starts[6], Vec2(10, 10));
  EXPECT_EQ(starts[7], Vec2(90, 90));
}

TEST(Team, AnAgentsControllerIsItsClasssOrTheOverride) {
  const Scenario sc = twoClassTeam();
  const AgentController robot = makeAgentController(sc, 5, std::nullopt);
  EXPECT_EQ(robot.shape().name(), "quadratic");
  EXPECT_EQ(robot.radius(), 10.0);
  EXPECT_EQ(robot.powerLaw().name(), "variable");
  const AgentController mower = makeAgentController(sc, 6, std::nullopt);
  EXPECT_EQ(mower.shape().name(), "disk");
  EXPECT_EQ(mower.radius(), 5.0);
  EXPECT_EQ(mower.powerLaw().name(), "250");
  PowerParams k;
  k.law = "constant";
  k.k = 700.0;
  EXPECT_EQ(makeAgentController(sc, 0, k).powerLaw().name(), "700");
  EXPECT_EQ(makeAgentController(sc, 7, k).powerLaw().name(), "700");
  EXPECT_THROW(makeAgentController(sc, 8, std::nullopt), std::invalid_argument);
  EXPECT_THROW(makeAgentController(sc, -1, std::nullopt), std::invalid_argument);
}

TEST(Team, MissionBuildsTheTeamOfTheClasses) {
  // Six paper robots (quadratic, R = 10, variable law), then the two mowers (disk, R = 5,
  // K = 250) at their explicit starts.
  const Scenario sc = twoClassTeam();
  const Mission m(sc);
  EXPECT_EQ(m.agentClass(), (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1}));
  ASSERT_EQ(m.agents().size(), 8u);
  for (std::size_t id = 0; id < 8; ++id) {
    const bool mower = id >= 6;
    EXPECT_EQ(m.agents()[id].shape().name(), mower ? "disk" : "quadratic") << id;
    EXPECT_EQ(m.agents()[id].radius(), mower ? 5.0 : 10.0) << id;
    EXPECT_EQ(m.agents()[id].powerLaw().name(), mower ? "250" : "variable") << id;
  }
  EXPECT_EQ(m.positions()[6], Vec2(10, 10));
  EXPECT_EQ(m.positions()[7], Vec2(90, 90));
  EXPECT_EQ(m.positions(), teamStarts(sc, m.map().domain(), sc.seed));
  EXPECT_EQ(m.powerName(), "variable");
}

TEST(Team, PowerNameIsTheFirstAgentsOrTheOverride) {
  Scenario sc = twoClassTeam();
  EXPECT_EQ(teamPowerName(sc, std::nullopt), "variable");
  PowerParams k;
  k.law = "constant";
  k.k = 333.3333;
  EXPECT_EQ(teamPowerName(sc, k), "333.3333");
  std::swap(sc.classes[0], sc.classes[1]);
  EXPECT_EQ(teamPowerName(sc, std::nullopt), "250");
  sc.classes.clear();
  EXPECT_THROW(teamPowerName(sc, std::nullopt), std::invalid_argument);
}

TEST(Team, StepsOfAnIntervalRoundAndAreAtLeastOne) {
  EXPECT_EQ(stepsOf(1.0, 0.1), 10u);  // the paper's objective period
  EXPECT_EQ(stepsOf(0.26, 0.1), 3u);  // rounded to the nearest step
  EXPECT_EQ(stepsOf(0.24, 0.1), 2u);
  EXPECT_EQ(stepsOf(0.01, 0.1), 1u);  // shorter than a step: every step
  EXPECT_EQ(stepsOf(0.0, 0.1), 1u);
  EXPECT_EQ(stepsOf(-1.0, 0.1), 1u);  // no wrap-around to 2⁶⁴ − 10
  EXPECT_EQ(stepsOf(std::nan(""), 0.1), 1u);
  Scenario sc = test::paperScenario();
  sc.objectives.period = 2.5;
  sc.dt = 0.5;
  EXPECT_EQ(objectivePeriodSteps(sc), 5u);
}

}  // namespace
}  // namespace cov
