#pragma once

#include <cov/action/ActionShape.h>
#include <cov/action/PowerLaw.h>
#include <cov/core/CoverageMap.h>
#include <cov/core/CoveragePatch.h>
#include <cov/motion/Footprint.h>
#include <cov/motion/GeodesicField.h>
#include <cov/motion/Kinematics.h>
#include <cov/motion/MotionLaw.h>
#include <cov/motion/SafetyFilter.h>

#include <memory>
#include <optional>

namespace cov {

/// What one agent decided over one step: its power, its motion and the integrals behind them.
struct AgentDecision {
  double power{0.0};     //!< K_i (eq. 6 or constant)
  MotionCommand motion;  //!< stage 1: the motion law's u for the controlled point
  BaseCommand base;      //!< stage 4: what the base receives for motion.u (drive())
  FootprintIntegrals footprint;
};

/// One agent's controller: from its map, its pose and its objective, the power K_i,
/// the velocity u_i, the base command and the deposit of the step. The same code runs
/// in-process (Mission) and inside a cov-agent process, in the order of docs/ARCHITECTURE.md
/// "One agent's step": decide() (stage 1), the filters that change motion.u (stages 2–3),
/// drive() (stage 4).
class AgentController {
 public:
  AgentController(std::unique_ptr<ActionShape> shape, std::unique_ptr<PowerLaw> power,
                  const MotionParams& motion, double bodyRadius = 0.0,
                  const KinematicsParams& kinematics = {}, bool lineOfSight = false);

  /// Decides the step [t, t + dt] from the map at t with the footprint centred at `position`
  /// (the controlled point z). The deposit α·gain over the footprint is left in deposit(),
  /// stamped t + dt. On a domain with obstacles the objective is reached along its geodesic
  /// field (docs/MODEL.md §10), recomputed when the objective moves. No allocation once the
  /// patch has grown to the footprint's size and the field is built (after the first call).
  const AgentDecision& decide(const CoverageMap& map, const Vec2& position,
                              const std::optional<Vec2>& objective, double dt);
  /// The same at the pose's controlled point z (kinematics().controlledPoint(pose)).
  const AgentDecision& decide(const CoverageMap& map, const Pose& pose,
                              const std::optional<Vec2>& objective, double dt);
  /// Stage 4: the base command for the last decision's motion.u at the pose's heading, into
  /// last().base.
  const BaseCommand& drive(const Pose& pose);

  /// The wall guard (docs/MODEL.md §10) on the decided u, after any other filter of u and
  /// before the kinematics: u limited so that the body at `pose` enters no occupied cell over
  /// the step, along its actual path (the unicycle's arc), and, given the safety filter's
  /// planes of this command (TeamSafety::planes()), leaves none of them (docs/MODEL.md §9).
  /// Without obstacles nothing changes.
  const AgentDecision& guardWalls(const Domain& domain, const Pose& pose, double dt,
                                  const PlaneSet& pairs = {});

  const AgentDecision& last() const { return decision_; }
  /// Replaces the decided velocity u_i by the one the safety filter made of it (stage 2 of
  /// the step, docs/MODEL.md §9), so that the command and the logs carry what moves.
  void setSafeVelocity(const SafetyResult& r) {
    decision_.motion.u = r.u;
    decision_.motion.avoiding = r.active;
  }
  const CoveragePatch& deposit() const { return deposit_; }
  double radius() const { return motion_.params().radius; }
  double bodyRadius() const { return bodyRadius_; }
  bool lineOfSight() const { return lineOfSight_; }
  const ActionShape& shape() const { return *shape_; }
  const PowerLaw& powerLaw() const { return *power_; }
  const MotionLaw& motionLaw() const { return motion_; }
  const Kinematics& kinematics() const { return kinematics_; }

 private:
  std::unique_ptr<ActionShape> shape_;
  std::unique_ptr<PowerLaw> power_;
  MotionLaw motion_;
  double bodyRadius_;
  std::unique_ptr<GeodesicField> field_;  // on a domain with obstacles, from the first call
  Kinematics kinematics_;
  bool lineOfSight_;           // the action stops at walls (docs/MODEL.md §10)
  std::vector<double> sight_;  // its weights over the footprint's box
  AgentDecision decision_;
  CoveragePatch deposit_;
};

}  // namespace cov
