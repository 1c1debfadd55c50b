// The walls of a domain with obstacles, as the motion sees them: the distance from a body's
// path to the occupied cells, whether a body overlaps one, and the wall guard that limits a
// velocity so that the body never does (docs/MODEL.md §10).
#pragma once

#include <cov/core/Domain.h>
#include <cov/core/Types.h>
#include <cov/motion/Kinematics.h>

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
Vec2 guardWalls(const Domain& domain, double bodyRadius, const Vec2& p, const Vec2& u, double dt);

/// The wall guard for a unicycle (docs/MODEL.md §10): u is the controlled point's velocity,
/// and the body at pose.p follows the arc of the base command `kinematics` makes of it over dt
/// (Kinematics::step). The arc lies within min(sagitta, arc/2) of its chord, so the chord is
/// kept at wallClearance() plus that from the walls. u itself when clear; else u without its
/// component into the nearest wall; else, by bisection, the most of that whose forward part
/// is clear, down to its turning part alone (v = 0: a turn in place never moves the body).
Vec2 guardWalls(const Domain& domain, double bodyRadius, const Pose& pose, const Vec2& u, double dt,
                const Kinematics& kinematics);

}  // namespace cov
