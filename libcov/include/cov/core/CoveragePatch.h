#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace cov {

/// Increments of Λ over a rectangle of cells, as one agent deposits them over one step.
///
/// `stamp` is the time at which the increments are part of Λ: the end of the step over which
/// they were deposited. A map at a later time applies them scaled by e^{A·(t − stamp)}
/// (docs/ARCHITECTURE.md, "Why the map can be shared by deltas"), so patches commute and a late
/// patch lands exactly where an on-time one would have.
struct CoveragePatch {
  double stamp{0.0};  //!< [time units]
  int cx0{0};         //!< first column of the rectangle (may be off the grid)
  int cy0{0};         //!< first row of the rectangle (may be off the grid)
  int width{0};       //!< columns
  int height{0};      //!< rows
  /// width*height increments, row-major from (cx0, cy0); zero where nothing was deposited.
  std::vector<double> increments;

  /// Resizes to w×h zeros; allocates only when the capacity is exceeded.
  void reset(int x0, int y0, int w, int h) {
    resize(x0, y0, w, h);
    std::fill(increments.begin(), increments.end(), 0.0);
  }
  double& at(int col, int row) {
    return increments[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(col)];
  }
  double at(int col, int row) const {
    return increments[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(col)];
  }
  /// Resizes to w×h without clearing: for a writer that sets every increment. Allocates only
  /// when the capacity is exceeded.
  void resize(int x0, int y0, int w, int h) {
    cx0 = x0;
    cy0 = y0;
    width = w;
    height = h;
    increments.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  }
  bool empty() const { return width <= 0 || height <= 0; }
};

}  // namespace cov
