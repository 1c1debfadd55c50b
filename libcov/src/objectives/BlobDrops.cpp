#include "objectives/BlobDrops.h"

#include <algorithm>

#include "util/Lanes.h"

namespace cov::blob {

namespace {

// Bit k (k < 4, k < count) set when owner[k] == s. Reads 4 owners: the sentinels at the end of
// the owner image keep the last cells' reads inside it.
unsigned ownersIn(const int* owner, int s, int count) {
  const unsigned valid = count >= 4 ? 0xFu : (1u << count) - 1u;
  return lanes::bits(lanes::load<lanes::I4>(owner) == s) & valid;
}

// The end of the run of equal owners that starts at i: the first index past i whose owner
// differs (the sentinels at the end of the array differ from every owner).
std::size_t runEnd(const int* owner, std::size_t i) {
  const int slot = owner[i];
  for (;; i += 4) {
    const unsigned same = lanes::bits(lanes::load<lanes::I4>(owner + i) == slot);
    if (same != 0xF) return i + static_cast<std::size_t>(__builtin_ctz(~same));
  }
}

// Releases the points of slot `s` (within `box`): the uncovered ones join D_blob, its count,
// its box and, when it is listed, its list.
//
// The box is often several times the blob (eroded points that joined it from afar), so it is
// searched 4 cells at a time (ownersIn()); the pixels join D_blob's list in raster order.
void release(int s, const Box& box, Workspace& w) {
  for (int y = box.y0; y <= box.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w.cols);
    int first = w.cols;
    int last = -1;
    for (int x0 = box.x0; x0 <= box.x1; x0 += 4) {
      for (unsigned found = ownersIn(w.owner.data() + row + x0, s, box.x1 - x0 + 1); found != 0;
           found &= found - 1) {
        const int x = x0 + __builtin_ctz(found);
        const std::size_t i = row + static_cast<std::size_t>(x);
        w.owner[i] = -1;
        if (!w.uncovered[i]) continue;
        const int p = w.padded(x, y);
        w.blob[static_cast<std::size_t>(p)] = 1;
        ++w.blobCount;
        first = std::min(first, x);
        last = x;
        if (w.listed) w.pixels.push_back(Px{p, x, y});
      }
    }
    if (last < 0) continue;
    w.blobBox.add(first, y);
    w.blobBox.add(last, y);
  }
}

}  // namespace

void dropObjectives(std::vector<Objective>& objectives, double mergeDistance, Workspace& w) {
  const Domain& d = *w.domain;
  w.kept.clear();
  w.keptSlot.clear();
  w.keptBox.clear();
  const double merge2 = mergeDistance * mergeDistance;
  for (std::size_t j = 0; j < objectives.size(); ++j) {
    const Objective& o = objectives[j];
    const int s = w.objSlot[j];
    const auto si = static_cast<std::size_t>(s);
    bool drop = !w.uncovered[d.linearIndex(o.cell.cx, o.cell.cy)];
    drop = drop || std::any_of(w.kept.begin(), w.kept.end(), [&](const Objective& k) {
             return (k.position - o.position).squaredNorm() < merge2;
           });
    if (drop) {
      release(s, w.objBox[j], w);
      w.slotIndex[si] = -1;
      w.freeSlots.push_back(s);
      continue;
    }
    w.slotIndex[si] = static_cast<int>(w.kept.size());
    w.kept.push_back(o);
    w.keptSlot.push_back(s);
    w.keptBox.push_back(w.objBox[j]);
  }
  objectives.swap(w.kept);
  w.objSlot.swap(w.keptSlot);
  w.objBox.swap(w.keptBox);
}

// Per slot, the error of its cells, over the runs of one owner in raster order (Π is a few
// dozen blobs: a row holds a few runs, and the branch is taken per run, not per cell). Each
// slot's error is summed in raster order, which fixes its rounding.
void sumRegionErrors(const CoverageMap& map, Workspace& w) {
  const Domain& d = map.domain();
  const double* target = d.targetData();
  const double* phi = d.phiData();
  const double* stored = map.storage();
  const double scale = map.scale();
  std::fill(w.slotError.begin(), w.slotError.end(), 0.0);
  const int* own = w.owner.data();
  const std::size_t n = d.cellCount();
  for (std::size_t i = 0; i < n;) {
    const int slot = own[i];
    const std::size_t a = i;
    i = runEnd(own, i);
    if (slot < 0) continue;
    double error = w.slotError[static_cast<std::size_t>(slot)];
    for (std::size_t k = a; k < i; ++k) {
      const double e = target[k] - scale * stored[k];
      error += phi[k] * e * e;
    }
    w.slotError[static_cast<std::size_t>(slot)] = error;
  }
  w.objError.resize(w.objSlot.size());
  for (std::size_t j = 0; j < w.objSlot.size(); ++j) {
    w.objError[j] = w.slotError[static_cast<std::size_t>(w.objSlot[j])];
  }
}

}  // namespace cov::blob
