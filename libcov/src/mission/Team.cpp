#include <cov/mission/Team.h>
#include <cov/mission/TeamSafety.h>
#include <cov/motion/WallGuard.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace cov {

namespace {
// A uniform double in [0, 1) from 53 random bits: the same numbers on every platform
// (std::uniform_real_distribution is not specified bit for bit).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
constexpr long kMaxStartAttempts = 1000000;
}  // namespace

std::vector<Vec2> teamStarts(const Scenario& scenario, const Domain& domain, std::uint64_t seed) {
  if (domain.insideCount() == 0) throw std::invalid_argument("teamStarts(): D_x has no cell");
  std::mt19937_64 rng(seed);
  const auto& g = domain.geometry();
  std::vector<Vec2> starts;
  // With the safety filter a start is redrawn closer than safeStartDistance to one before it:
  // the filter keeps pairs beyond d_min from a team that starts so (docs/MODEL.md §9). O(N)
  // a draw.
  std::vector<double> offsets;  // safetyOffset of each start's class
  double offset = 0.0;          // the current class's
  const auto apart = [&](const Vec2& p) {
    if (!scenario.safety.enabled()) return true;
    for (std::size_t j = 0; j < starts.size(); ++j)
      if ((p - starts[j]).norm() <
          safeStartDistance(scenario.safety.minSeparation, offset, offsets[j]))
        return false;
    return true;
  };
  for (const AgentClass& c : scenario.classes) {
    offset = safetyOffset(c);
    const double clearance =
        startRadius(c.bodyRadius, Kinematics(c.kinematics, c.motion.maxSpeed), scenario.dt);
    if (!c.starts.empty()) {
      starts.insert(starts.end(), c.starts.begin(), c.starts.end());
      offsets.insert(offsets.end(), c.starts.size(), offset);
      continue;
    }
    for (int k = 0; k < c.count; ++k) {
      for (long attempt = 0;; ++attempt) {  // rejection sampling over the mask
        if (attempt == kMaxStartAttempts)
          throw std::invalid_argument(
              "teamStarts(): no start in D_x at least [safety] "
              "min_separation from the others after 10^6 draws");
        const Vec2 p(g.xMin + unit(rng) * (g.xMax - g.xMin),
                     g.yMin + unit(rng) * (g.yMax - g.yMin));
        const auto cell = domain.cellAt(p);
        // In D_x, the body (a unicycle's with its controlled point's disc, whatever the
        // heading) clear of every occupied cell (docs/MODEL.md §10) and, with the
        // safety filter, d_min from the others; without obstacles and [safety] both tests
        // always hold and the draws are the paper's.
        if (cell && domain.inside(cell->cx, cell->cy) && !overlapsObstacle(domain, p, clearance) &&
            apart(p)) {
          starts.push_back(p);
          offsets.push_back(offset);
          break;
        }
      }
    }
  }
  return starts;
}

std::vector<double> teamHeadings(const Scenario& scenario, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ kHeadingStream);
  std::vector<double> out;
  std::size_t inClass = 0;  // the agent's index inside its class
  const std::vector<int> classes = teamClasses(scenario);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    inClass = i > 0 && classes[i] == classes[i - 1] ? inClass + 1 : 0;
    const AgentClass& c = scenario.classes[static_cast<std::size_t>(classes[i])];
    const double theta = -kPi + 2.0 * kPi * unit(rng);  // drawn for every agent, used or not
    out.push_back(!c.kinematics.unicycle() ? 0.0
                  : c.headings.empty()     ? theta
                                           : wrapAngle(c.headings[inClass]));
  }
  return out;
}

std::vector<Pose> teamPoses(const Scenario& scenario, const Domain& domain, std::uint64_t seed) {
  const std::vector<Vec2> starts = teamStarts(scenario, domain, seed);
  const std::vector<double> headings = teamHeadings(scenario, seed);
  std::vector<Pose> out(starts.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Pose{starts[i], headings[i]};
  return out;
}

std::vector<Kinematics> teamKinematics(const Scenario& scenario) {
  std::vector<Kinematics> out;
  for (const int ci : teamClasses(scenario)) {
    const AgentClass& c = scenario.classes[static_cast<std::size_t>(ci)];
    out.emplace_back(c.kinematics, c.motion.maxSpeed);
  }
  return out;
}

std::vector<int> teamClasses(const Scenario& scenario) {
  std::vector<int> out;
  for (std::size_t ci = 0; ci < scenario.classes.size(); ++ci)
    out.insert(out.end(), static_cast<std::size_t>(scenario.classes[ci].size()),
               static_cast<int>(ci));
  return out;
}

AgentController makeAgentController(const AgentClass& c, const std::optional<PowerParams>& power) {
  return AgentController(makeActionShape(c.shape), makePowerLaw(power.value_or(c.power)), c.motion,
                         c.bodyRadius, c.kinematics, c.lineOfSight);
}

AgentController makeAgentController(const Scenario& scenario, int id,
                                    const std::optional<PowerParams>& power) {
  const std::vector<int> classes = teamClasses(scenario);
  if (id < 0 || id >= static_cast<int>(classes.size()))
    throw std::invalid_argument("makeAgentController(): agent " + std::to_string(id) +
                                " is not in the team of " + std::to_string(classes.size()));
  const auto ci = static_cast<std::size_t>(classes[static_cast<std::size_t>(id)]);
  return makeAgentController(scenario.classes[ci], power);
}

std::string teamPowerName(const Scenario& scenario, const std::optional<PowerParams>& power) {
  if (power) return powerSettingName(*power);
  const std::vector<int> classes = teamClasses(scenario);
  if (classes.empty()) throw std::invalid_argument("teamPowerName(): the team has no agent");
  return powerSettingName(scenario.classes[static_cast<std::size_t>(classes.front())].power);
}

std::size_t stepsOf(double interval, double dt) {
  // Clamped before the cast: a negative or NaN ratio must not wrap to a huge count.
  const double steps = std::round(interval / dt);
  return steps >= 1.0 ? static_cast<std::size_t>(steps) : 1;
}

std::size_t objectivePeriodSteps(const Scenario& scenario) {
  return stepsOf(scenario.objectives.period, scenario.dt);
}

}  // namespace cov
