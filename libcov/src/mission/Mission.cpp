#include <cov/mission/Mission.h>
#include <cov/mission/Team.h>
#include <cov/motion/WallGuard.h>

#include <algorithm>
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
  poses_ = teamPoses(scenario_, map_.domain(), seed_);
  for (std::size_t i = 0; i < poses_.size(); ++i)
    positions_.push_back(agents_[i].kinematics().controlledPoint(poses_[i]));
  pathLengths_.assign(agents_.size(), 0.0);
  selector_ = makeObjectiveSelector(scenario_.objectives);
  assignments_.assign(agents_.size(), ObjectiveAssignment{});
  startTime_ = map_.time();
  metrics_.start(map_, totalSteps_ + 1);
  if (scenario_.safety.enabled()) safety_.emplace(scenario_);
  minSeparation_ = closestPair(poses_);
}

std::string Mission::powerName() const { return agents_.front().powerLaw().name(); }

void Mission::step() {
  if (stepIndex_ % objectivePeriodSteps_ == 0) selector_->update(map_, positions_, assignments_);

  // Every agent decides from the same map Λ(t), at its controlled point, in the stages of
  // docs/ARCHITECTURE.md "One agent's step"; then the map moves to t + dt by the exact step
  // of eq. (1): decay everything, then add each deposit (docs/MODEL.md §4).
  const Domain& domain = map_.domain();
  double powerSum = 0.0;
  if (safety_)
    for (std::size_t i = 0; i < agents_.size(); ++i) safety_->see(i, positions_[i]);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    powerSum += agents_[i].decide(map_, positions_[i], assignments_[i].point, dt_).power;
    // Stage 2: the command made safe from the poses at t (docs/MODEL.md §9).
    if (safety_) avoidanceActive_ += safety_->apply(i, agents_[i], poses_[i].theta, dt_).active;
    agents_[i].guardWalls(domain, poses_[i], dt_, safety_ ? safety_->planes() : PlaneSet{});
    agents_[i].drive(poses_[i]);
  }
  map_.advanceTo(startTime_ + static_cast<double>(stepIndex_ + 1) * dt_);
  for (const AgentController& a : agents_) map_.applyPatch(a.deposit());

  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentDecision& d = agents_[i].last();
    const Kinematics& k = agents_[i].kinematics();
    poses_[i] = k.step(poses_[i], d.motion.u, d.base, dt_);  // docs/MODEL.md §8
    positions_[i] = k.controlledPoint(poses_[i]);
    pathLengths_[i] += k.distance(d.motion.u, d.base, dt_);
    // O((2r/h + 3)²) cells per agent, with obstacles only.
    if (overlapsObstacle(domain, poses_[i].p, agents_[i].bodyRadius())) ++obstacleIncursions_;
  }
  minSeparation_ = std::min(minSeparation_, closestPair(poses_));
  ++stepIndex_;
  metrics_.record(map_, powerSum / static_cast<double>(agents_.size()),
                  static_cast<int>(selector_->objectives().size()));
}

void Mission::run() {
  while (!done()) step();
}

}  // namespace cov
