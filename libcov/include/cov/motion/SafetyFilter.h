// The safety filter: each robot's command changed as little as possible so that no two robots
// come closer than d_min over a step (docs/MODEL.md §9). Stage 2 of an agent's step, between
// the motion law and the kinematics, in Mission::step and in cov-agent alike.
#pragma once

#include <cov/core/Types.h>
#include <cov/motion/Kinematics.h>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace cov {

/// [safety] of a scenario. minSeparation 0: no filter (the paper's robots, points that pass
/// through each other).
struct SafetyParams {
  double minSeparation{0.0};  //!< d_min between any two robots' centres [units]
  bool enabled() const { return minSeparation > 0.0; }
};

/// A constraint a·u ≥ b on a velocity u, |a| = 1.
struct HalfPlane {
  Vec2 a{1.0, 0.0};
  double b{0.0};
};

/// The velocities the base can realise for its controlled point: the disk |u| ≤ maxSpeed
/// (infinity: none) and up to four more half-planes (a unicycle's saturation box).
struct ControlSet {
  double maxSpeed{std::numeric_limits<double>::infinity()};
  std::array<HalfPlane, 4> sides{};
  int sideCount{0};
  /// A bound on |Δz − u·dt| over one step: how far the controlled point may end from where
  /// u·dt takes it (0 for the single integrator, docs/MODEL.md §9) [units].
  double stepError{0.0};
};

/// Half-planes a velocity must keep, e.g. the neighbours' planes of the safety filter's last
/// call (SafetyFilter::neighbourPlanes()), which the wall guard must not leave when it slides
/// a filtered command (docs/MODEL.md §9). Empty: every velocity holds.
struct PlaneSet {
  const HalfPlane* planes{nullptr};
  std::size_t count{0};
  /// Whether u satisfies every plane, to the filter's own rounding tolerance. O(count).
  bool holds(const Vec2& u) const;
};

/// The velocity nearest to u0 (Euclidean) that satisfies every plane of `planes[0, n)` and
/// |u| ≤ radius, exactly: the minimiser is u0, a projection onto one boundary, or a vertex of
/// two, and every such candidate is tried (docs/MODEL.md §9). O(n³) for n planes; allocates
/// nothing. std::nullopt when the set is empty.
std::optional<Vec2> nearestFeasible(const Vec2& u0, const HalfPlane* planes, std::size_t n,
                                    double radius);

/// The smallest distance between any two of `points` (+infinity for fewer than two), the
/// measure of summary.json's min_separation. Every pair below 32 points; above, a sweep along
/// x, O(N log N) for a team spread over its domain; the same value either way.
double closestPair(const std::vector<Vec2>& points);
/// The same between the poses' reference points p (the bodies' centres).
double closestPair(const std::vector<Pose>& poses);

/// One robot as the filter sees it.
struct SafetyBody {
  Vec2 point{0.0, 0.0};  //!< its controlled point: p, or the unicycle's z [units]
  double offset{0.0};    //!< |z − p| (0 for the single integrator) [units]
  double maxSpeed{0.0};  //!< the largest speed of its controlled point [units/time]
  /// How old its pose is at this decision [time units]. 0: a pose of this tick, whose robot
  /// either runs this filter from the same poses or is held still (docs/MODEL.md §9).
  double age{0.0};
};

/// What the filter did to one command.
struct SafetyResult {
  Vec2 u{0.0, 0.0};     //!< the safe command
  bool active{false};   //!< u differs from the nominal command
  bool stopped{false};  //!< no safe command in the set: stop (u = 0)
  int constraints{0};   //!< neighbours close enough to constrain u this step
};

/// The pairwise discrete-time barrier of docs/MODEL.md §9, solved per agent.
class SafetyFilter {
 public:
  /// @throw std::invalid_argument when minSeparation ≤ 0.
  SafetyFilter(const SafetyParams& params, std::size_t teamSize);

  /// The command of agent `self` over the next dt: the u nearest to `nominal` in `set` that
  /// keeps every pair (self, j) apart by d_min + the two offsets at the end of the step,
  /// given that a neighbour of age 0 takes its half of each pair's margin and an older one
  /// may have moved at its maxSpeed since (its whole age plus the step). O(N) to find the
  /// neighbours (N ≤ a few hundred here), then O(m³) for the m that can bind (few: those
  /// within d_min + 2·(speed·dt) + offsets). No allocation after construction.
  /// `realised` is the velocity the base makes of `nominal` by its own saturation (within
  /// `set`): when it keeps every pair apart, the command is left as it is (the kinematics
  /// saturate it as without the filter); else the result is within `set`, which the base
  /// realises exactly.
  const SafetyResult& filter(std::size_t self, const std::vector<SafetyBody>& team,
                             const Vec2& nominal, const Vec2& realised, double dt,
                             const ControlSet& set);
  /// The same with the base's saturation taken as the nearest point of `set`.
  const SafetyResult& filter(std::size_t self, const std::vector<SafetyBody>& team,
                             const Vec2& nominal, double dt, const ControlSet& set);

  double minSeparation() const { return params_.minSeparation; }
  const SafetyResult& last() const { return result_; }
  /// The neighbours' planes of the last filter() call (SafetyResult::constraints of them),
  /// valid until the next call.
  PlaneSet neighbourPlanes() const {
    return {planes_.data(), static_cast<std::size_t>(result_.constraints)};
  }

 private:
  SafetyParams params_;
  std::vector<HalfPlane> planes_;  // the neighbours' planes, then the set's sides
  SafetyResult result_;
};

}  // namespace cov
