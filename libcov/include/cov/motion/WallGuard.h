// The walls of a domain with obstacles, as the motion sees them: the distance from a body's
// path to the occupied cells, whether a body overlaps one, and the wall guard that limits a
// velocity so that the body never does (docs/MODEL.md §10).
#pragma once

#include <cov/core/Domain.h>
#include <cov/core/Types.h>
#include <cov/motion/Kinematics.h>
#include <cov/motion/SafetyFilter.h>

#include <cstdint>
#include <vector>

namespace cov {

/// The distance from the segment [a, b] to the nearest occupied cell (a closed square of side
/// h), looked for among the cells within `reach` of the segment: +∞ when there is none that
/// close. Costs O((|b − a| + 2·reach)²/h²) cells, a few flops each.
double obstacleDistance(const Domain& domain, const Vec2& a, const Vec2& b, double reach);

/// Whether a body of radius r at p overlaps an occupied cell (an incursion): p in an occupied
/// cell, or an occupied square closer than r to p.
bool overlapsObstacle(const Domain& domain, const Vec2& p, double bodyRadius);

/// The clearance the wall guard keeps between a body and the walls: its radius and a margin
/// far below the grid's resolution, so that rounding never lets the body touch a wall.
double wallClearance(const Domain& domain, double bodyRadius);

/// The cells a body of radius r may stand on (1), centred at their centre: not occupied and
/// at wallClearance() from every occupied cell. O(N·(2r/h + 3)²) for the N cells.
std::vector<std::uint8_t> drivableCells(const Domain& domain, double bodyRadius);

/// The wall guard (docs/MODEL.md §10): the velocity closest to u that keeps the body of radius
/// r on the segment p → p + u·dt at wallClearance() from every occupied cell. u itself when
/// the segment is clear; else u without its component into the nearest wall (it slides
/// along it) when that is clear; else the longest clear part of that, by bisection. The body
/// at p is assumed clear (a start in a wall is refused, and the guard keeps it so). Costs a
/// few obstacleDistance() calls; allocates nothing. Without obstacles, u unchanged.
/// With the safety filter's planes of u (`pairs`, docs/MODEL.md §9) the slide is taken only
/// when it keeps them; else u itself is shortened, which keeps every plane that holds at 0.
Vec2 guardWalls(const Domain& domain, double bodyRadius, const Vec2& p, const Vec2& u, double dt,
                const PlaneSet& pairs = {});

/// The radius of the disc around the controlled point z that the wall guard keeps clear
/// (docs/MODEL.md §10): the body's r for a single integrator (z = p); for a unicycle r + ℓ,
/// which holds the body at p = z − ℓ·(cos θ, sin θ) whatever the heading, plus the buffer
/// b = Kinematics::stepDeviation(dt) that z keeps between steps. The geodesic field and the
/// objectives are laid out for it.
double controlledPointRadius(double bodyRadius, const Kinematics& kinematics, double dt);

/// The clearance of a start's p: r for a single integrator; controlledPointRadius() + ℓ for
/// a unicycle, so that the controlled point's disc is clear whatever the heading.
double startRadius(double bodyRadius, const Kinematics& kinematics, double dt);

/// The wall guard for a unicycle (docs/MODEL.md §10): u is the controlled point's velocity.
/// Over dt z runs along the circular arc of the base command `kinematics` makes of u
/// (Kinematics::step), within min(sagitta, arc/2) of its chord; the guard keeps the disc of
/// radius r + ℓ around z clear all along that arc (then the body is), and z's disc of
/// controlledPointRadius() clear where it ends. u itself when that holds; else u without its
/// component into the wall nearest z (z slides along it), tilted away from the wall by the
/// least that clears the turning arc; else the longest clear part of that, by bisection (0:
/// the robot stops, z stays). z's disc at the pose is assumed clear (a start is drawn or
/// checked with startRadius(), the guard keeps it so). A few dozen obstacleDistance() calls
/// at most; allocates nothing.
/// With the safety filter's planes (`pairs`) as for the single integrator: a slide or tilt
/// only when it keeps them, else u itself shortened.
Vec2 guardWalls(const Domain& domain, double bodyRadius, const Pose& pose, const Vec2& u, double dt,
                const Kinematics& kinematics, const PlaneSet& pairs = {});

}  // namespace cov
