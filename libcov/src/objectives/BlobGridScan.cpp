#include "objectives/BlobGridScan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "util/Lanes.h"

namespace cov::blob {

namespace {

// D_blob's pixels found along one row: their count, first and last column.
struct RowScan {
  std::size_t count;
  int first, last;
};

// One row of the grid, row-major arrays from the row's first cell.
struct RowInput {
  const double* target;
  const double* stored;  // M, with Λ = s·M
  const double* inside;  // Domain::insideWeightData(): 1 inside D_x, 0 outside
  const int* owner;
  double s, tolerance;
};

// uncovered[c] = 1 when the cell is inside D_x and Λ* − Λ > 𝔗·Λ*, as isUncovered() decides it
// (Λ = s·M as CoverageMap::value() computes it: the same products, so the same decisions, at
// equality too); blob[c] = 1 when uncovered and in no π_j.
void scanCells(const RowInput& in, std::uint8_t* uncovered, std::uint8_t* blob, int c, int n,
               RowScan& scan) {
  for (; c < n; ++c) {
    const double t = in.target[c];
    const bool u = in.inside[c] != 0.0 && t - in.s * in.stored[c] > in.tolerance * t;
    const bool free = u && in.owner[c] < 0;
    uncovered[c] = u ? 1 : 0;
    blob[c] = free ? 1 : 0;
    if (!free) continue;
    ++scan.count;
    scan.first = std::min(scan.first, c);
    scan.last = c;
  }
}

// The same decision for 4 cells from k, as masks. On the baseline lanes only: the AVX2
// functions may fuse t − s·M into one rounding (FMA), which would decide otherwise than
// CoverageMap::value() at equality.
COV_LANES_INLINE lanes::I4 uncovered4(const RowInput& in, int k) {
  using lanes::load;
  using lanes::V2;
  const V2 t0 = load<V2>(in.target + k);
  const V2 t1 = load<V2>(in.target + k + 2);
  const lanes::I4 belowTolerance =
      lanes::narrow(t0 - in.s * load<V2>(in.stored + k) > in.tolerance * t0,
                    t1 - in.s * load<V2>(in.stored + k + 2) > in.tolerance * t1);
  const lanes::I4 inside =
      lanes::narrow(load<V2>(in.inside + k) != 0.0, load<V2>(in.inside + k + 2) != 0.0);
  return belowTolerance & inside;
}

// scanCells() on G = 16 or 4 cells from c at once, without a branch per cell: the masks of
// G cells narrowed to bytes, stored as flags, and D_blob's count, first and last column taken
// from the two words of its flags (byte k of a word is cell 8·word + k).
template <int G>
COV_LANES_INLINE void scanGroup(const RowInput& in, std::uint8_t* uncovered, std::uint8_t* blob,
                                int c, RowScan& scan) {
  static_assert(G == 4 || G == 16, "a group is 4 or 16 cells");
  lanes::I4 u[4] = {};
  lanes::I4 free[4] = {};
  for (int q = 0; q < G / 4; ++q) {
    u[q] = uncovered4(in, c + 4 * q);
    free[q] = lanes::load<lanes::I4>(in.owner + c + 4 * q) < 0;
  }
  const lanes::I16 uBytes = lanes::bytes(u[0], u[1], u[2], u[3]) & 1;
  const lanes::I16 blobBytes = uBytes & lanes::bytes(free[0], free[1], free[2], free[3]);
  std::memcpy(uncovered + c, &uBytes, G);
  std::memcpy(blob + c, &blobBytes, G);
  std::uint64_t word[2];
  std::memcpy(word, &blobBytes, sizeof word);
  if ((word[0] | word[1]) == 0) return;
  // Flags of 0 or 1: the byte sum of a word is the high byte of its product by 0x01…01.
  constexpr std::uint64_t kOnes = 0x0101010101010101ull;
  scan.count += static_cast<std::size_t>((word[0] * kOnes) >> 56) +
                static_cast<std::size_t>((word[1] * kOnes) >> 56);
  const int first = word[0] != 0 ? __builtin_ctzll(word[0]) / 8 : 8 + __builtin_ctzll(word[1]) / 8;
  const int last =
      word[1] != 0 ? 8 + (63 - __builtin_clzll(word[1])) / 8 : (63 - __builtin_clzll(word[0])) / 8;
  scan.first = std::min(scan.first, c + first);
  scan.last = c + last;
}

// A row: 16 cells a step, then 4 (e.g. 4 of a row of 100), then one by one.
void scanRow(const RowInput& in, std::uint8_t* uncovered, std::uint8_t* blob, int n,
             RowScan& scan) {
  int c = 0;
  for (; c + 16 <= n; c += 16) scanGroup<16>(in, uncovered, blob, c, scan);
  for (; c + 4 <= n; c += 4) scanGroup<4>(in, uncovered, blob, c, scan);
  scanCells(in, uncovered, blob, c, n, scan);
}

}  // namespace

namespace {

// The margin of a tile's crossing time: a covered cell is taken as possibly uncovered once its
// Λ/Λ*, decayed from the scan, is within 1e-9 of 1 − 𝔗 (the rounding of Λ = s·M and of the
// test is 1e-16 relative, and of s over 10⁵ steps 1e-11), and 1e-6 time units early.
constexpr double kCrossingRatioMargin = 1e-9;
constexpr double kCrossingTimeMargin = 1e-6;

// Scans tile (tx, ty): its flags, its part of D_blob's count, spans and box, and its crossing
// time from its covered cells' smallest Λ/Λ* (decaying as e^{A·t}).
void scanTile(const CoverageMap& map, double tolerance, int tx, int ty, Workspace& w) {
  const Domain& d = map.domain();
  const int x0 = tx << CoverageMap::kTileShift;
  const int x1 = std::min(x0 + CoverageMap::kTile, w.cols);
  const int y0 = ty << CoverageMap::kTileShift;
  const int y1 = std::min(y0 + CoverageMap::kTile, w.rows);
  const int n = x1 - x0;
  const double* target = d.targetData();
  const double* invTarget = d.inverseTargetData();
  const double* stored = map.storage();
  const double* inside = d.insideWeightData();
  const double scale = map.scale();
  double minRatio = std::numeric_limits<double>::infinity();
  for (int r = y0; r < y1; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * static_cast<std::size_t>(w.cols) +
                            static_cast<std::size_t>(x0);
    RowScan scan{0, n, -1};
    const RowInput in{target + row,         stored + row, inside + row,
                      w.owner.data() + row, scale,        tolerance};
    std::uint8_t* uncovered = w.uncovered.data() + row;
    scanRow(in, uncovered, w.blob.data() + w.padded(x0, r), n, scan);
    for (int c = 0; c < n; ++c)
      if (inside[row + static_cast<std::size_t>(c)] != 0.0 && !uncovered[c])
        minRatio = std::min(minRatio, scale * stored[row + static_cast<std::size_t>(c)] *
                                          invTarget[row + static_cast<std::size_t>(c)]);
    if (scan.count == 0) continue;
    auto& span = w.rowSpan[static_cast<std::size_t>(r)];
    span.first = std::min(span.first, x0 + scan.first);
    span.second = std::max(span.second, x0 + scan.last);
    w.blobCount += scan.count;
    w.blobBox.add(x0 + scan.first, r);
    w.blobBox.add(x0 + scan.last, r);
  }
  const std::size_t t =
      static_cast<std::size_t>(ty) *
          static_cast<std::size_t>((w.cols + CoverageMap::kTile - 1) >> CoverageMap::kTileShift) +
      static_cast<std::size_t>(tx);
  const double threshold = (1.0 - tolerance) + kCrossingRatioMargin;
  if (!(minRatio < std::numeric_limits<double>::infinity())) {
    w.tileCrossing[t] = std::numeric_limits<double>::infinity();
  } else if (minRatio <= threshold) {
    w.tileCrossing[t] = map.time();  // at the next update
  } else {
    // Λ/Λ* = minRatio·e^{A(t' − t)} reaches the threshold at t' = t + ln(minRatio/θ)/(−A).
    w.tileCrossing[t] =
        map.time() + std::log(minRatio / threshold) / -map.A() - kCrossingTimeMargin;
  }
  w.tileWrites[t] = map.tileWrites(t);
}

}  // namespace

void scanGrid(const CoverageMap& map, double tolerance, Workspace& w) {
  const bool full = w.fullScan || w.alwaysFull || w.scannedGeneration != map.generation();
  w.blobCount = 0;
  w.blobBox = Box::empty();
  std::fill(w.rowSpan.begin(), w.rowSpan.end(), std::pair<int, int>(w.cols, -1));
  const double now = map.time();
  w.lastTilesScanned = 0;
  std::size_t t = 0;
  for (int ty = 0; ty < map.tilesY(); ++ty)
    for (int tx = 0; tx < map.tilesX(); ++tx, ++t) {
      if (!full && map.tileWrites(t) == w.tileWrites[t] && now < w.tileCrossing[t]) continue;
      scanTile(map, tolerance, tx, ty, w);
      ++w.lastTilesScanned;
    }
  w.scannedGeneration = map.generation();
  w.fullScan = false;
}

void listBlob(Workspace& w) {
  for (int y = w.blobBox.y0; y <= w.blobBox.y1; ++y) {
    const std::uint8_t* row = w.blob.data() + w.padded(0, y);
    const auto span = w.rowSpan[static_cast<std::size_t>(y)];
    for (int x = span.first; x <= span.second; ++x) {
      if (row[x] != 0) w.pixels.push_back(Px{w.padded(x, y), x, y});
    }
  }
}

}  // namespace cov::blob
