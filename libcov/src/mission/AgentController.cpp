#include <cov/mission/AgentController.h>
#include <cov/motion/WallGuard.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/Lanes.h"

namespace cov {

AgentController::AgentController(std::unique_ptr<ActionShape> shape,
                                 std::unique_ptr<PowerLaw> power, const MotionParams& motion,
                                 double bodyRadius, const KinematicsParams& kinematics,
                                 bool lineOfSight)
    : shape_(std::move(shape)),
      power_(std::move(power)),
      motion_(motion),
      bodyRadius_(bodyRadius),
      kinematics_(kinematics, motion.maxSpeed),
      lineOfSight_(lineOfSight) {
  if (!shape_ || !power_) throw std::invalid_argument("AgentController: null shape or power law");
}

const AgentDecision& AgentController::decide(const CoverageMap& map, const Vec2& position,
                                             const std::optional<Vec2>& objective, double dt) {
  AgentDecision& d = decision_;
  d.footprint = Footprint::evaluate(map, *shape_, radius(), position, deposit_,
                                    lineOfSight_ ? &sight_ : nullptr);
  // No footprint on D_x (the agent is off the domain): no error to act on, no power spent.
  d.power = d.footprint.cells > 0 ? power_->power(d.footprint.weightedError) : 0.0;
  const Domain& domain = map.domain();
  if (!domain.hasObstacles() || !objective) {
    d.motion = motion_.command(d.footprint, position, objective);  // eq. (11) bit for bit
  } else {
    if (!field_ || &field_->domain() != &domain)
      field_ = std::make_unique<GeodesicField>(map.domainPtr(),
                                               controlledPointRadius(bodyRadius_, kinematics_, dt));
    field_->setGoal(*objective);
    // Look ahead as far as the footprint reaches (docs/MODEL.md §10).
    const int lookahead = std::max(1, static_cast<int>(std::ceil(radius() / domain.resolution())));
    const std::optional<GlobalPull> pull = field_->guide(position, lookahead);
    // No way on the grid (the objective walled off): eq. (11)'s line, which the guard stops.
    d.motion = pull ? motion_.command(d.footprint, pull)
                    : motion_.command(d.footprint, position, objective);
  }

  // α = K·σ̃ held over the step, integrated exactly (docs/MODEL.md §4); σ̃ = σ/normaliser.
  const double scale =
      d.footprint.cells > 0 ? d.power * map.depositGain(dt) / d.footprint.normaliser : 0.0;
  lanes::scale(deposit_.increments.data(), deposit_.increments.size(), scale);
  deposit_.stamp = map.time() + dt;
  return d;
}

const AgentDecision& AgentController::decide(const CoverageMap& map, const Pose& pose,
                                             const std::optional<Vec2>& objective, double dt) {
  return decide(map, kinematics_.controlledPoint(pose), objective, dt);
}

const BaseCommand& AgentController::drive(const Pose& pose) {
  decision_.base = kinematics_.command(decision_.motion.u, pose.theta);
  return decision_.base;
}

}  // namespace cov

namespace cov {

const AgentDecision& AgentController::guardWalls(const Domain& domain, const Pose& pose, double dt,
                                                 const PlaneSet& pairs) {
  decision_.motion.u =
      kinematics_.unicycle()
          ? cov::guardWalls(domain, bodyRadius_, pose, decision_.motion.u, dt, kinematics_, pairs)
          : cov::guardWalls(domain, bodyRadius_, pose.p, decision_.motion.u, dt, pairs);
  return decision_;
}

}  // namespace cov
