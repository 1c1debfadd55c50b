// Stage 2 of every agent's step (docs/ARCHITECTURE.md "One agent's step"): the safety filter
// of docs/MODEL.md §9 for a scenario's team, the one call of Mission::step and cov-agent.
#pragma once

#include <cov/mission/AgentController.h>
#include <cov/motion/SafetyFilter.h>
#include <cov/scenario/Scenario.h>

#include <cstddef>
#include <vector>

namespace cov {

/// What the safety filter needs of a team: each agent's controlled point at the step's
/// start, its offset and top speed, and what its base can realise. No allocation after
/// construction.
class TeamSafety {
 public:
  /// @throw std::invalid_argument when the scenario has no [safety].
  explicit TeamSafety(const Scenario& scenario);

  /// Agent i as every filter of this step sees it: its controlled point z and its pose's age
  /// (0: of this step's tick).
  void see(std::size_t i, const Vec2& z, double age = 0.0);
  /// Agent i's decided velocity made safe, in place (AgentController::setSafeVelocity), from
  /// its heading theta (the unicycle's realisable set turns with it).
  const SafetyResult& apply(std::size_t i, AgentController& agent, double theta, double dt);
  /// The neighbours' planes of the last filter() or apply() (docs/MODEL.md §9), which the
  /// wall guard keeps when it slides that command (AgentController::guardWalls).
  PlaneSet planes() const { return filter_.neighbourPlanes(); }
  /// The filter's result for agent i's velocity u at heading theta, whose base (kinematics)
  /// would realise u by its own saturation without the filter.
  const SafetyResult& filter(std::size_t i, const Vec2& u, const Kinematics& kinematics,
                             double theta, double dt);

  /// The velocities of its controlled point agent i's base realises from heading theta
  /// over dt: the single integrator's disk |u| ≤ k; the unicycle's rectangle |h·u| ≤ k,
  /// |h⊥·u| ≤ ℓ·ω_max (h the heading) with its step error |u|·ω_max·dt²/2 (docs/MODEL.md §9).
  ControlSet controlSet(std::size_t i, double theta, double dt) const;
  const std::vector<SafetyBody>& bodies() const { return bodies_; }

 private:
  struct Limits {
    bool unicycle{false};
    double maxSpeed{0.0};  // k
    double offset{0.0};    // ℓ
    double omegaMax{0.0};  // ω_max
  };
  SafetyFilter filter_;
  std::vector<Kinematics> kinematics_;  // of every agent (teamKinematics)
  std::vector<SafetyBody> bodies_;
  std::vector<Limits> limits_;
};

/// The smallest distance at which two agents of these offsets may start (docs/MODEL.md §9):
/// d_min + 2·(ℓ_i + ℓ_j), so that their controlled points start d_min + ℓ_i + ℓ_j apart
/// whatever the headings. d_min for two single integrators.
double safeStartDistance(double minSeparation, double offsetI, double offsetJ);
/// ℓ of a class for the filter: its offset for the unicycle, 0 for the single integrator.
double safetyOffset(const AgentClass& c);

}  // namespace cov
