// The images and tables of Algorithm 1 (BlobObjectiveSelector), one pixel per cell (row = cy,
// column = cx), kept between updates so that an update on a map of the same size allocates
// nothing once they have grown. Each step of the algorithm has its own file beside this one,
// called in this order by BlobObjectiveSelector::update():
//   BlobGridScan    π⁰ and D_blob (line 14) in one branch-free pass over the grid
//   BlobDrops       lines 1–13: objectives dropped, their π_j released; the error over each π_j
//   BlobSearch      lines 15–24: blob passes until D_blob is empty, with
//     BlobLabelling   line 16: connected components, sparse (flood fill) or dense (OpenCV)
//     BlobErosion     line 23: the 3×3 erosion of what no objective took
//   BlobNearest     line 25: eroded points to the nearest blob
#pragma once

#include <cov/core/Domain.h>
#include <cov/objectives/Objective.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace cov::blob {

// The owner image ends in kOwnerSentinels cells of kEndOfOwners (no slot, not −1), so that a
// run of one owner stops at the end of the image without a bound test, 4 cells at a time.
constexpr std::size_t kOwnerSentinels = 4;
constexpr int kEndOfOwners = -2;
// The label image has kLabelSlack more cells than its padded size, for 4-wide reads at its end.
constexpr std::size_t kLabelSlack = 4;

// A box of cells, bounds inclusive; empty() has x1 < x0.
struct Box {
  int x0, y0, x1, y1;
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  void add(const Box& o) {
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
  std::size_t area() const {
    return x1 < x0 ? std::size_t{0}
                   : static_cast<std::size_t>(x1 - x0 + 1) * static_cast<std::size_t>(y1 - y0 + 1);
  }
  static Box empty() {
    return Box{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1};
  }
};

// A pixel of D_blob: its index in the padded images and its cell.
struct Px {
  int p, x, y;
};

// One connected component of a blob pass.
struct Component {
  std::size_t begin, end;  // its pixels in componentPixels (sparse passes only)
  std::size_t area;
  std::int64_t sumX, sumY;  // Σ of the pixels' coordinates relative to the pass's origin
  std::int64_t key;         // first 2×2 block in raster order (see labelSparse())
  int label;
  Box box;
};

// Π is stored by slot: owner holds a slot per cell, slotIndex maps a slot to its objective's
// index in Ψ. Slots do not move when objectives before them are dropped, so the owner image
// needs no renumbering pass; a dropped objective's cells are released by scanning its bounding
// box, and its slot is free again.
//
// D_blob is a padded image (a zero frame of one pixel: the zero border of the erosion, and
// neighbour tests without bounds checks), all zero between updates. A sparse D_blob is also
// kept as the list of its pixels (`pixels`, in any order: the sparse labelling sorts by key,
// and only the rounding of the error sums depends on it); see BlobLabelling.h.
struct Workspace {
  std::shared_ptr<const Domain> domain;  // the images' geometry
  int rows{0}, cols{0}, stride{0};       // stride = cols + 2 (padded images)

  // Per cell: slot of the π_j holding it, −1: none; then kOwnerSentinels × kEndOfOwners.
  std::vector<int> owner;
  std::vector<std::uint8_t> uncovered;       // per cell: 1 inside D_x and outside π⁰
  std::vector<std::pair<int, int>> rowSpan;  // per row: first and last column of D_blob
  std::vector<std::uint8_t> blob;            // padded: D_blob (lines 14–24)
  std::vector<int> label;                    // padded (and kLabelSlack more): component labels
  std::vector<std::uint8_t> drivable;  // where a body fits (docs/MODEL.md §10); empty: anywhere
  int nextLabel{1};                    // labels only grow: older passes never clash

  // The scan of π⁰ by the map's tiles (BlobGridScan.h), per tile: the map's write count at its
  // last scan, and the earliest time one of its covered cells may be uncovered (+∞: none).
  // The next scan is over every tile when `fullScan` (a reset, an update that ended with
  // uncovered cells in no π_j, or every update with BlobScan::full) or the map's generation
  // is another.
  std::vector<std::uint32_t> tileWrites;
  std::vector<double> tileCrossing;
  std::uint64_t scannedGeneration{0};
  bool fullScan{true};
  bool alwaysFull{false};
  std::size_t lastTilesScanned{0};

  // D_blob of the coming pass: its pixel count, its bounding box, whether it is listed.
  std::size_t blobCount{0};
  Box blobBox{Box::empty()};
  bool listed{false};

  // Per slot.
  std::vector<int> slotIndex;  // objective index, −1: free
  std::vector<int> freeSlots;
  std::vector<double> slotError;  // Σ Φ (Λ* − Λ)² over the slot's cells, without h²
  // Per objective (parallel to Ψ).
  std::vector<int> objSlot;
  std::vector<Box> objBox;  // bounding box of π_j
  std::vector<double> objError;
  // The same, being rebuilt by the drops (swapped in).
  std::vector<Objective> kept;
  std::vector<int> keptSlot;
  std::vector<Box> keptBox;

  std::vector<Px> pixels, nextPixels;    // D_blob of this pass, of the next
  std::vector<Px> eroded;                // points removed by line 23
  std::vector<int> erodedOwner;          // their objective index, line 25
  std::vector<std::uint8_t> blockHolds;  // line 25: per block, whether it holds a point of Π
  std::vector<Px> componentPixels;
  std::vector<Component> components;
  std::vector<std::size_t> order;  // components in raster order of their keys
  std::vector<std::size_t> rejected;
  // Dense passes, per OpenCV label: the slot of its new objective (−1: rejected), the
  // objective's index and its error.
  std::vector<int> labelSlot, labelIndex;
  std::vector<double> labelError;

  std::size_t cellOf(const Px& q) const {
    return static_cast<std::size_t>(q.y) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(q.x);
  }
  int padded(int x, int y) const { return (y + 1) * stride + (x + 1); }

  // Empty images and tables for the grid of `d`.
  void reset(const std::shared_ptr<const Domain>& d, double bodyRadius);
  // A free slot (or a new one) for the objective at `index`.
  int allocateSlot(int index);
};

}  // namespace cov::blob
