// The line-of-sight option of an action shape (docs/MODEL.md §10): the action stops at walls.
#pragma once

#include <cov/core/Domain.h>
#include <cov/core/Types.h>

namespace cov {

/// Whether the segment from p to the centre of cell (cx, cy) crosses no occupied cell (the
/// cells it passes through, by an exact grid traversal; the last cell itself is not tested).
/// O(|centre − p|/h).
bool inSight(const Domain& domain, const Vec2& p, int cx, int cy);

/// The footprint's weights for an action that stops at walls, over the box of cells
/// [x0, x0 + width) × [y0, y0 + height), row-major into `out`: 1 for a cell of D_x in sight of
/// p, else 0. Cells farther than `radius` from p (by their centre) get 0 without a traversal.
/// O(πR²/h² · R/h).
void sightWeights(const Domain& domain, const Vec2& p, double radius, int x0, int y0, int width,
                  int height, double* out);

}  // namespace cov
