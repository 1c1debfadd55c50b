#include <cov/mission/Mission.h>
#include <cov/mission/Team.h>
#include <cov/motion/WallGuard.h>

#include <stdexcept>

namespace cov {

Mission::Mission(const Scenario& scenario, const Options& options)
    : Mission(scenario, scenario.buildDomain(), options) {}

Mission::Mission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
                 const Options& options)
    : scenario_(scenario),
      dt_(scenario.dt),
      totalSteps_(scenario.steps()),
      objectivePeriodSteps_(objectivePeriodSteps(scenario)),
      seed_(options.seed.value_or(scenario.seed)),
      map_(std::move(domain), scenario.A, scenario.B) {
  if (!(dt_ > 0.0)) throw std::invalid_argument("Mission: dt must be > 0");
  classOf_ = teamClasses(scenario_);
  agents_.reserve(classOf_.size());
  for (const int ci : classOf_)
    agents_.push_back(
        makeAgentController(scenario_.classes[static_cast<std::size_t>(ci)], options.power));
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

  const Domain& domain = map_.domain();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const Vec2 u = agents_[i].guardWalls(domain, positions_[i], dt_).motion.u;
    positions_[i] += u * dt_;  // ṗ = u (holonomic); D_p = R²
    pathLengths_[i] += u.norm() * dt_;
    // O((2r/h + 3)²) cells per agent, with obstacles only.
    if (overlapsObstacle(domain, positions_[i], agents_[i].bodyRadius())) ++obstacleIncursions_;
  }
  ++stepIndex_;
  metrics_.record(map_, powerSum / static_cast<double>(agents_.size()),
                  static_cast<int>(selector_->objectives().size()));
}

void Mission::run() {
  while (!done()) step();
}

}  // namespace cov
