// The vocabulary of libcov: the types every part of the library speaks.
#pragma once

#include <mrpt/containers/CDynamicGrid.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace cov {

/// A point or a vector in the world frame [units]. x to the right, y up.
using Vec2 = Eigen::Vector2d;

/// A scalar field over the domain (Λ, Φ, Λ*), on MRPT's grid: row-major, index cx + cy*sizeX,
/// cell (cx, cy) covers [xMin + cx*h, xMin + (cx+1)*h) × [yMin + cy*h, yMin + (cy+1)*h).
using ScalarGrid = mrpt::containers::CDynamicGrid<double>;

/// A per-cell flag over the domain (1 = the cell belongs to D_x).
using MaskGrid = mrpt::containers::CDynamicGrid<std::uint8_t>;

/// Integer cell coordinates (column cx along x, row cy along y).
struct CellIndex {
  int cx{0};
  int cy{0};
  bool operator==(const CellIndex& o) const { return cx == o.cx && cy == o.cy; }
};

}  // namespace cov
