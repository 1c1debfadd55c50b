#include <cov/mission/Mission.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace cov {

namespace {
// A uniform double in [0, 1) from 53 random bits: the same numbers on every platform
// (std::uniform_real_distribution is not specified bit for bit).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

std::vector<Vec2> teamStarts(const Scenario& scenario, const Domain& domain, std::uint64_t seed) {
  if (domain.insideCount() == 0) throw std::invalid_argument("teamStarts(): D_x has no cell");
  std::mt19937_64 rng(seed);
  const auto& g = domain.geometry();
  std::vector<Vec2> starts;
  for (const AgentClass& c : scenario.classes) {
    if (!c.starts.empty()) {
      starts.insert(starts.end(), c.starts.begin(), c.starts.end());
      continue;
    }
    for (int k = 0; k < c.count; ++k) {
      for (;;) {  // rejection sampling over the mask; ends because D_x has a cell
        const Vec2 p(g.xMin + unit(rng) * (g.xMax - g.xMin), g.yMin + unit(rng) * (g.yMax - g.yMin));
        const auto cell = domain.cellAt(p);
        if (cell && domain.inside(cell->cx, cell->cy)) {
          starts.push_back(p);
          break;
        }
      }
    }
  }
  return starts;
}

Mission::Mission(const Scenario& scenario, const Options& options)
    : Mission(scenario, scenario.buildDomain(), options) {}

Mission::Mission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
                 const Options& options)
    : scenario_(scenario),
      dt_(scenario.dt),
      totalSteps_(scenario.steps()),
      objectivePeriodSteps_(std::max<std::size_t>(
          1, static_cast<std::size_t>(std::llround(scenario.objectives.period / scenario.dt)))),
      seed_(options.seed.value_or(scenario.seed)),
      map_(std::move(domain), scenario.A, scenario.B) {
  if (!(dt_ > 0.0)) throw std::invalid_argument("Mission: dt must be > 0");
  for (std::size_t ci = 0; ci < scenario_.classes.size(); ++ci) {
    const AgentClass& c = scenario_.classes[ci];
    const int n = c.starts.empty() ? c.count : static_cast<int>(c.starts.size());
    for (int k = 0; k < n; ++k) {
      agents_.emplace_back(makeActionShape(c.shape), makePowerLaw(options.power.value_or(c.power)),
                           c.motion);
      classOf_.push_back(static_cast<int>(ci));
    }
  }
  if (agents_.empty()) throw std::invalid_argument("Mission: the team has no agent");
  positions_ = teamStarts(scenario_, map_.domain(), seed_);
  pathLengths_.assign(agents_.size(), 0.0);
  selector_ = makeObjectiveSelector(scenario_.objectives);
  assignments_.assign(agents_.size(), ObjectiveAssignment{});
  startTime_ = map_.time();
  metrics_.start(map_, totalSteps_ + 1);
}

std::string Mission::powerName() const { return agents_.front().powerLaw().name(); }

void Mission::step() {
  if (stepIndex_ % objectivePeriodSteps_ == 0) selector_->update(map_, positions_, assignments_);

  // Every agent decides from the same map Λ(t); then the map moves to t + dt by the exact
  // step of eq. (1): decay everything, then add each deposit (docs/MODEL.md §4).
  double powerSum = 0.0;
  for (std::size_t i = 0; i < agents_.size(); ++i)
    powerSum += agents_[i].decide(map_, positions_[i], assignments_[i].point, dt_).power;
  map_.advanceTo(startTime_ + static_cast<double>(stepIndex_ + 1) * dt_);
  for (const AgentController& a : agents_) map_.applyPatch(a.deposit());

  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const Vec2 u = agents_[i].last().motion.u;
    positions_[i] += u * dt_;  // ṗ = u (holonomic); D_p = R²
    pathLengths_[i] += u.norm() * dt_;
  }
  ++stepIndex_;
  metrics_.record(map_, powerSum / static_cast<double>(agents_.size()),
                  static_cast<int>(selector_->objectives().size()));
}

void Mission::run() {
  while (!done()) step();
}

}  // namespace cov
