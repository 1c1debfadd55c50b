#include <cov/mission/Team.h>
#include <cov/mission/TeamSafety.h>

#include <cmath>
#include <stdexcept>

namespace cov {

double safeStartDistance(double minSeparation, double offsetI, double offsetJ) {
  return minSeparation + 2.0 * (offsetI + offsetJ);
}

double safetyOffset(const AgentClass& c) {
  return c.kinematics.unicycle() ? c.kinematics.offset : 0.0;
}

TeamSafety::TeamSafety(const Scenario& scenario)
    : filter_(scenario.safety, static_cast<std::size_t>(scenario.agentCount())),
      kinematics_(teamKinematics(scenario)) {
  for (const int ci : teamClasses(scenario)) {
    const AgentClass& c = scenario.classes[static_cast<std::size_t>(ci)];
    Limits l;
    l.unicycle = c.kinematics.unicycle();
    l.maxSpeed = c.motion.maxSpeed;
    l.offset = safetyOffset(c);
    l.omegaMax = l.unicycle ? c.kinematics.omegaMax : 0.0;
    limits_.push_back(l);
    SafetyBody b;
    b.offset = l.offset;
    // The fastest the controlled point moves: k, or the rectangle's corner for the unicycle.
    b.maxSpeed = kinematics_[limits_.size() - 1].controlledPointMaxSpeed();
    bodies_.push_back(b);
  }
}

void TeamSafety::see(std::size_t i, const Vec2& z, double age) {
  bodies_[i].point = z;
  bodies_[i].age = age;
}

ControlSet TeamSafety::controlSet(std::size_t i, double theta, double dt) const {
  const Limits& l = limits_[i];
  ControlSet set;
  if (!l.unicycle) {
    set.maxSpeed = l.maxSpeed;  // ṗ = u, |u| ≤ k_i (eq. (16))
    return set;
  }
  // ż = v·h + ℓω·h⊥ at θ: u is realised exactly (no saturation) inside |h·u| ≤ k,
  // |h⊥·u| ≤ ℓ·ω_max. Over the step ż turns with θ: |Δz − u·dt| ≤ |u|·|ω|·dt²/2.
  const Vec2 h(std::cos(theta), std::sin(theta));
  const Vec2 across(-h.y(), h.x());
  const double side = l.offset * l.omegaMax;
  set.sides = {HalfPlane{h, -l.maxSpeed}, HalfPlane{-h, -l.maxSpeed}, HalfPlane{across, -side},
               HalfPlane{-across, -side}};
  set.sideCount = 4;
  set.stepError = kinematics_[i].stepDeviation(dt);
  return set;
}

const SafetyResult& TeamSafety::filter(std::size_t i, const Vec2& u, const Kinematics& k,
                                       double theta, double dt) {
  // What the base would realise of u without the filter: its own saturation (Kinematics).
  const Vec2 realised = k.unicycle() ? k.velocityAt(k.command(u, theta), theta) : k.bounded(u);
  return filter_.filter(i, bodies_, u, realised, dt, controlSet(i, theta, dt));
}

const SafetyResult& TeamSafety::apply(std::size_t i, AgentController& agent, double theta,
                                      double dt) {
  const SafetyResult& r = filter(i, agent.last().motion.u, agent.kinematics(), theta, dt);
  agent.setSafeVelocity(r);
  return r;
}

}  // namespace cov
