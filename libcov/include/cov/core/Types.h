// The vocabulary of libcov: the types every part of the library speaks.
#pragma once

#include <mrpt/containers/CDynamicGrid.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace cov {

/// A point or a vector in the world frame [units]. x to the right, y up.
using Vec2 = Eigen::Vector2d;

/// π, to the double nearest it.
inline constexpr double kPi = 3.14159265358979323846;

/// MRPT's grid, with moves. CDynamicGrid declares a virtual destructor, which switches off its
/// implicit moves: a class holding one would copy every cell on a move. This one copies the
/// geometry and takes the cells; copies stay deep. A moved-from grid is empty (0 × 0).
template <typename T>
class MovableGrid : public mrpt::containers::CDynamicGrid<T> {
  using Base = mrpt::containers::CDynamicGrid<T>;

 public:
  using Base::Base;
  MovableGrid(const MovableGrid&) = default;
  MovableGrid& operator=(const MovableGrid&) = default;
  // Base(0, 0, 0, 0, 1): an empty grid, no cells allocated (the default one has 200 × 200).
  MovableGrid(MovableGrid&& other) noexcept : Base(0.0, 0.0, 0.0, 0.0, 1.0) { take(other); }
  MovableGrid& operator=(MovableGrid&& other) noexcept {
    if (this != &other) take(other);
    return *this;
  }
  ~MovableGrid() override = default;

  /// The cells, row-major (index cx + cy·sizeX), for loops that visit many of them.
  T* cells() { return this->m_map.data(); }
  const T* cells() const { return this->m_map.data(); }

 private:
  void take(MovableGrid& other) noexcept {
    this->m_map = std::move(other.m_map);
    other.m_map.clear();
    this->m_x_min = other.m_x_min;
    this->m_x_max = other.m_x_max;
    this->m_y_min = other.m_y_min;
    this->m_y_max = other.m_y_max;
    this->m_resolution = other.m_resolution;
    this->m_size_x = std::exchange(other.m_size_x, 0);
    this->m_size_y = std::exchange(other.m_size_y, 0);
  }
};

/// A scalar field over the domain (Λ, Φ, Λ*), on MRPT's grid: row-major, index cx + cy*sizeX,
/// cell (cx, cy) covers [xMin + cx*h, xMin + (cx+1)*h) × [yMin + cy*h, yMin + (cy+1)*h).
using ScalarGrid = MovableGrid<double>;

/// A per-cell flag over the domain (1 = the cell belongs to D_x).
using MaskGrid = MovableGrid<std::uint8_t>;

/// Integer cell coordinates (column cx along x, row cy along y).
struct CellIndex {
  int cx{0};
  int cy{0};
  bool operator==(const CellIndex& o) const { return cx == o.cx && cy == o.cy; }
};

}  // namespace cov
