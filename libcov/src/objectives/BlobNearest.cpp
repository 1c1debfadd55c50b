#include "objectives/BlobNearest.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace cov::blob {

namespace {

// An eroded point nearly always touches Π: square rings of pixels around it, stopped once a
// ring's nearest possible point is farther than the best found, settle it in one or two rings.
// Past kPixelRings rings the search goes on over blocks of kBlock² pixels that know whether
// they hold a point of Π, so that a point far from every blob costs blocks, not pixels.
constexpr int kPixelRings = 4;
constexpr int kBlockShift = 3;
constexpr int kBlock = 1 << kBlockShift;

// The nearest point of Π to one eroded point at a time.
class NearestSearch {
 public:
  explicit NearestSearch(Workspace& w)
      : w_(w),
        blockCols_((w.cols + kBlock - 1) >> kBlockShift),
        blockRows_((w.rows + kBlock - 1) >> kBlockShift) {}

  // The index of the objective whose π_j holds the nearest point to (x, y), −1: none.
  int nearestTo(int x, int y) {
    x_ = x;
    y_ = y;
    best_ = std::numeric_limits<int>::max();
    bestIndex_ = -1;
    if (!searchPixelRings()) searchBlockRings();
    return bestIndex_;
  }

 private:
  void consider(int cx, int cy) {
    const int sl = w_.owner[static_cast<std::size_t>(cy * w_.cols + cx)];
    if (sl < 0) return;
    const int d2 = (cx - x_) * (cx - x_) + (cy - y_) * (cy - y_);
    const int j = w_.slotIndex[static_cast<std::size_t>(sl)];
    if (d2 < best_ || (d2 == best_ && j < bestIndex_)) {
      best_ = d2;
      bestIndex_ = j;
    }
  }

  // The pixels at Chebyshev distance r from the point, within the image.
  void scanPixelRing(int r) {
    const int cols = w_.cols;
    const int rows = w_.rows;
    const int cx0 = std::max(x_ - r, 0);
    const int cx1 = std::min(x_ + r, cols - 1);
    if (y_ - r >= 0) {
      for (int cx = cx0; cx <= cx1; ++cx) consider(cx, y_ - r);
    }
    if (y_ + r < rows) {
      for (int cx = cx0; cx <= cx1; ++cx) consider(cx, y_ + r);
    }
    const int cy0 = std::max(y_ - r + 1, 0);
    const int cy1 = std::min(y_ + r - 1, rows - 1);
    if (x_ - r >= 0) {
      for (int cy = cy0; cy <= cy1; ++cy) consider(x_ - r, cy);
    }
    if (x_ + r < cols) {
      for (int cy = cy0; cy <= cy1; ++cy) consider(x_ + r, cy);
    }
  }

  // Rings 1 … kPixelRings; whether they settle the point (nothing nearer can lie beyond).
  bool searchPixelRings() {
    for (int r = 1; r <= kPixelRings; ++r) {
      if (r * r > best_) return true;
      if (x_ - r < 0 && y_ - r < 0 && x_ + r >= w_.cols && y_ + r >= w_.rows) {
        return true;  // the whole image seen
      }
      scanPixelRing(r);
    }
    return (kPixelRings + 1) * (kPixelRings + 1) > best_;
  }

  // Whether each block holds a point of Π (eroded points are not in Π yet): the AND of its
  // owners is negative when every one is −1. No branch per cell. Once per update, when the
  // first point needs it.
  void fillBlocks() {
    if (blocksReady_) return;
    std::vector<std::uint8_t>& holds = w_.blockHolds;
    holds.resize(static_cast<std::size_t>(blockCols_) * static_cast<std::size_t>(blockRows_));
    for (int jb = 0; jb < blockRows_; ++jb) {
      const int py0 = jb << kBlockShift;
      const int py1 = std::min(py0 + kBlock, w_.rows);
      for (int i = 0; i < blockCols_; ++i) {
        const int px0 = i << kBlockShift;
        const int px1 = std::min(px0 + kBlock, w_.cols);
        int all = -1;
        for (int cy = py0; cy < py1; ++cy) {
          const int* own =
              w_.owner.data() + static_cast<std::size_t>(cy) * static_cast<std::size_t>(w_.cols);
          for (int cx = px0; cx < px1; ++cx) all &= own[cx];
        }
        holds[static_cast<std::size_t>(jb * blockCols_ + i)] = all >= 0 ? 1 : 0;
      }
    }
    blocksReady_ = true;
  }

  void scanBlock(int i, int jb) {
    if (w_.blockHolds[static_cast<std::size_t>(jb * blockCols_ + i)] == 0) return;
    const int px0 = i << kBlockShift;
    const int py0 = jb << kBlockShift;
    const int px1 = std::min(px0 + kBlock, w_.cols) - 1;
    const int py1 = std::min(py0 + kBlock, w_.rows) - 1;
    const int dx = std::max({px0 - x_, 0, x_ - px1});
    const int dy = std::max({py0 - y_, 0, y_ - py1});
    if (dx * dx + dy * dy > best_) return;
    for (int cy = py0; cy <= py1; ++cy) {
      for (int cx = px0; cx <= px1; ++cx) consider(cx, cy);
    }
  }

  // The blocks, searched afresh (the pixel rings' best is kept, a valid bound): ring R of
  // blocks around the point's block holds no pixel nearer than (R − 1)·kBlock + 1.
  void searchBlockRings() {
    fillBlocks();
    const int bx = x_ >> kBlockShift;
    const int by = y_ >> kBlockShift;
    for (int R = 0;; ++R) {
      const std::int64_t near = R == 0 ? 0 : static_cast<std::int64_t>(R - 1) * kBlock + 1;
      if (near * near > best_) break;
      if (bx - R < 0 && by - R < 0 && bx + R >= blockCols_ && by + R >= blockRows_) break;
      const int i0 = std::max(bx - R, 0);
      const int i1 = std::min(bx + R, blockCols_ - 1);
      if (by - R >= 0) {
        for (int i = i0; i <= i1; ++i) scanBlock(i, by - R);
      }
      if (R > 0 && by + R < blockRows_) {
        for (int i = i0; i <= i1; ++i) scanBlock(i, by + R);
      }
      const int j0 = std::max(by - R + 1, 0);
      const int j1 = std::min(by + R - 1, blockRows_ - 1);
      if (R > 0 && bx - R >= 0) {
        for (int jb = j0; jb <= j1; ++jb) scanBlock(bx - R, jb);
      }
      if (R > 0 && bx + R < blockCols_) {
        for (int jb = j0; jb <= j1; ++jb) scanBlock(bx + R, jb);
      }
    }
  }

  Workspace& w_;
  const int blockCols_, blockRows_;
  bool blocksReady_{false};
  int x_{0}, y_{0};
  int best_{0};  // squared distance of the nearest point found
  int bestIndex_{-1};
};

}  // namespace

void joinNearestBlobs(const CoverageMap& map, std::vector<Objective>& objectives, Workspace& w) {
  if (objectives.empty() || w.eroded.empty()) return;
  NearestSearch search(w);
  w.erodedOwner.resize(w.eroded.size());
  for (std::size_t k = 0; k < w.eroded.size(); ++k) {
    w.erodedOwner[k] = search.nearestTo(w.eroded[k].x, w.eroded[k].y);
  }
  const double* target = map.domain().targetData();
  const double* phi = map.domain().phiData();
  for (std::size_t k = 0; k < w.eroded.size(); ++k) {
    const int j = w.erodedOwner[k];
    if (j < 0) continue;
    const auto ju = static_cast<std::size_t>(j);
    const Px& px = w.eroded[k];
    const std::size_t i = w.cellOf(px);
    w.owner[i] = w.objSlot[ju];
    ++objectives[ju].cells;
    const double e = target[i] - map.value(i);
    w.objError[ju] += phi[i] * e * e;
    w.objBox[ju].add(px.x, px.y);
  }
}

}  // namespace cov::blob
