#include "objectives/BlobGridScan.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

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

void scanGrid(const CoverageMap& map, double tolerance, Workspace& w) {
  const Domain& d = map.domain();
  const double* target = d.targetData();
  const double* stored = map.storage();
  const double* inside = d.insideWeightData();
  const double scale = map.scale();
  w.blobCount = 0;
  w.blobBox = Box::empty();
  for (int r = 0; r < w.rows; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * static_cast<std::size_t>(w.cols);
    RowScan scan{0, w.cols, -1};
    const RowInput in{target + row,         stored + row, inside + row,
                      w.owner.data() + row, scale,        tolerance};
    scanRow(in, w.uncovered.data() + row, w.blob.data() + w.padded(0, r), w.cols, scan);
    w.rowSpan[static_cast<std::size_t>(r)] = {scan.first, scan.last};
    if (scan.count == 0) continue;
    w.blobCount += scan.count;
    w.blobBox.add(scan.first, r);
    w.blobBox.add(scan.last, r);
  }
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
