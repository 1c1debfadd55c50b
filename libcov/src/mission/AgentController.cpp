#include <cov/mission/AgentController.h>

#include <stdexcept>

#include "util/Lanes.h"

namespace cov {

AgentController::AgentController(std::unique_ptr<ActionShape> shape,
                                 std::unique_ptr<PowerLaw> power, const MotionParams& motion)
    : shape_(std::move(shape)), power_(std::move(power)), motion_(motion) {
  if (!shape_ || !power_) throw std::invalid_argument("AgentController: null shape or power law");
}

const AgentDecision& AgentController::decide(const CoverageMap& map, const Vec2& position,
                                             const std::optional<Vec2>& objective, double dt) {
  AgentDecision& d = decision_;
  d.footprint = Footprint::evaluate(map, *shape_, radius(), position, deposit_);
  // No footprint on D_x (the agent is off the domain): no error to act on, no power spent.
  d.power = d.footprint.cells > 0 ? power_->power(d.footprint.weightedError) : 0.0;
  d.motion = motion_.command(d.footprint, position, objective);

  // α = K·σ̃ held over the step, integrated exactly (docs/MODEL.md §4); σ̃ = σ/normaliser.
  const double scale =
      d.footprint.cells > 0 ? d.power * map.depositGain(dt) / d.footprint.normaliser : 0.0;
  lanes::scale(deposit_.increments.data(), deposit_.increments.size(), scale);
  deposit_.stamp = map.time() + dt;
  return d;
}

}  // namespace cov
