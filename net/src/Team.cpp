#include <cov/net/Team.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cov::net {

std::vector<int> teamClasses(const Scenario& scenario) {
  std::vector<int> out;
  for (std::size_t ci = 0; ci < scenario.classes.size(); ++ci) {
    const AgentClass& c = scenario.classes[ci];
    const int n = c.starts.empty() ? c.count : static_cast<int>(c.starts.size());
    out.insert(out.end(), static_cast<std::size_t>(n), static_cast<int>(ci));
  }
  return out;
}

AgentController makeAgentController(const Scenario& scenario, int id,
                                    const std::optional<PowerParams>& power) {
  const std::vector<int> classes = teamClasses(scenario);
  if (id < 0 || id >= static_cast<int>(classes.size()))
    throw std::invalid_argument("makeAgentController(): agent " + std::to_string(id) +
                                " is not in the team of " + std::to_string(classes.size()));
  const AgentClass& c = scenario.classes[static_cast<std::size_t>(classes[static_cast<std::size_t>(id)])];
  return AgentController(makeActionShape(c.shape), makePowerLaw(power.value_or(c.power)), c.motion);
}

std::size_t objectivePeriodSteps(const Scenario& scenario) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(scenario.objectives.period / scenario.dt)));
}

std::size_t stepsOf(double interval, double dt) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(interval / dt)));
}

std::string powerName(const Scenario& scenario, const std::optional<PowerParams>& power) {
  if (scenario.classes.empty()) throw std::invalid_argument("powerName(): no class");
  return makePowerLaw(power.value_or(scenario.classes.front().power))->name();
}

std::string agentName(int id) { return "cov-agent-" + std::to_string(id); }

}  // namespace cov::net
