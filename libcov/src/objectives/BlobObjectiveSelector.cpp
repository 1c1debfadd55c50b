#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>

#include <opencv2/imgproc.hpp>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

namespace cov {

// The images of Algorithm 1, one pixel per cell (row = cy, column = cx), and the tables that go
// with them, kept between updates.
//
// Π is stored by slot: owner holds a slot per cell, slotIndex maps a slot to its objective's
// index in objectives_. Slots do not move when objectives before them are dropped, so the
// owner image needs no renumbering pass; a dropped objective's cells are released by scanning
// its bounding box, and its slot is free again.
//
// D_blob is a padded image (a zero frame of one pixel: the zero border of the erosion, and
// neighbour tests without bounds checks), all zero between updates. A pass on a sparse D_blob
// (few pixels for their bounding box, the incremental case) works from the list of its pixels
// (padded indices) by a flood fill; a pass on a dense one labels the box with OpenCV and works
// row by row, where OpenCV's block-based labelling beats the flood fill's scattered access.
// Both give the same components in the same order (see labelComponents()).
namespace {
// A blob pass labels with OpenCV when D_blob fills at least 1/kDenseFraction of a bounding box
// of at least kDenseMinArea pixels, and by a flood fill over its listed pixels otherwise.
constexpr std::size_t kDenseFraction = 4;
constexpr std::size_t kDenseMinArea = 4096;

// The owner image ends in kOwnerSentinels cells of kEndOfOwners (no slot, not −1), so that a
// run of one owner stops at the end of the image without a bound test, 4 cells at a time.
constexpr std::size_t kOwnerSentinels = 4;
constexpr int kEndOfOwners = -2;
// The label image has kLabelSlack more cells than its padded size, for 4-wide reads at its end.
constexpr std::size_t kLabelSlack = 4;

// π⁰ and D_blob along one row of n cells (row-major arrays from the row's first cell):
// uncovered[c] = 1 when the cell is inside D_x and Λ* − Λ > 𝔗·Λ*, as isUncovered() decides it
// (Λ = s·M as CoverageMap::value() computes it: the same products, so the same decisions, at
// equality too); blob[c] = 1 when uncovered and in no π_j. Counts D_blob's pixels into `scan`
// and widens its first and last column.
struct RowScan {
  std::size_t count;
  int first, last;
};

struct RowInput {
  const double* target;
  const double* stored;  // M, with Λ = s·M
  const double* inside;  // Domain::insideWeightData(): 1 inside D_x, 0 outside
  const int* owner;
  double s, tolerance;
};

void scanCells(const RowInput& in, std::uint8_t* uncovered, std::uint8_t* blob, int c, int n,
               RowScan& scan) {
  const double* target = in.target;
  for (; c < n; ++c) {
    const bool u = in.inside[c] != 0.0 && target[c] - in.s * in.stored[c] > in.tolerance * target[c];
    const bool free = u && in.owner[c] < 0;
    uncovered[c] = u ? 1 : 0;
    blob[c] = free ? 1 : 0;
    if (!free) continue;
    ++scan.count;
    scan.first = std::min(scan.first, c);
    scan.last = c;
  }
}

void scanRow(const RowInput& in, std::uint8_t* uncovered, std::uint8_t* blob, int n,
             RowScan& scan) {
  int c = 0;
#ifdef __SSE2__
  // 16 cells a step, without a branch per cell (the compiler does not vectorise the mix of
  // double compares and byte stores on SSE2): the 8 double masks and 4 owner masks are packed
  // to bytes. About 9 instructions per cell, against some 20 and a mispredicted branch at
  // every edge of Π for the scalar loop.
  const __m128d s2 = _mm_set1_pd(in.s);
  const __m128d tolerance2 = _mm_set1_pd(in.tolerance);
  const __m128d zero2 = _mm_setzero_pd();
  const __m128i zero = _mm_setzero_si128();
  const __m128i one = _mm_set1_epi8(1);
  __m128i counts = zero;
  const auto uncovered2 = [&](int k) {  // 2 cells from k: all ones (uncovered) or 0
    const __m128d t = _mm_loadu_pd(in.target + k);
    const __m128d e = _mm_sub_pd(t, _mm_mul_pd(s2, _mm_loadu_pd(in.stored + k)));
    return _mm_and_pd(_mm_cmpgt_pd(e, _mm_mul_pd(tolerance2, t)),
                      _mm_cmpneq_pd(_mm_loadu_pd(in.inside + k), zero2));
  };
  const auto uncovered4 = [&](int k) {  // 4 cells from k: −1 (uncovered) or 0 as int32
    const __m128d lo = uncovered2(k);
    const __m128d hi = uncovered2(k + 2);
    return _mm_castps_si128(
        _mm_shuffle_ps(_mm_castpd_ps(lo), _mm_castpd_ps(hi), _MM_SHUFFLE(2, 0, 2, 0)));
  };
  const auto free4 = [&](int k) {  // 4 cells from k: −1 (in no π_j) or 0
    return _mm_cmplt_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(in.owner + k)), zero);
  };
  for (; c + 16 <= n; c += 16) {
    const __m128i u = _mm_packs_epi16(_mm_packs_epi32(uncovered4(c), uncovered4(c + 4)),
                                      _mm_packs_epi32(uncovered4(c + 8), uncovered4(c + 12)));
    const __m128i f = _mm_packs_epi16(_mm_packs_epi32(free4(c), free4(c + 4)),
                                      _mm_packs_epi32(free4(c + 8), free4(c + 12)));
    const __m128i bl = _mm_and_si128(u, f);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(uncovered + c), _mm_and_si128(u, one));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(blob + c), _mm_and_si128(bl, one));
    const auto bits = static_cast<unsigned>(_mm_movemask_epi8(bl));
    if (bits == 0) continue;
    counts = _mm_add_epi64(counts, _mm_sad_epu8(_mm_and_si128(bl, one), zero));
    scan.first = std::min(scan.first, c + __builtin_ctz(bits));
    scan.last = c + 31 - __builtin_clz(bits);
  }
  scan.count += static_cast<std::size_t>(_mm_cvtsi128_si32(counts)) +
                static_cast<std::size_t>(_mm_cvtsi128_si32(_mm_unpackhi_epi64(counts, counts)));
  // 4 cells a step for what is left of the row (e.g. 4 of a row of 100).
  for (; c + 4 <= n; c += 4) {
    const __m128i u = _mm_packs_epi16(_mm_packs_epi32(uncovered4(c), zero), zero);
    const __m128i bl = _mm_and_si128(u, _mm_packs_epi16(_mm_packs_epi32(free4(c), zero), zero));
    const auto u4 = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_and_si128(u, one)));
    const auto bl4 = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_and_si128(bl, one)));
    std::memcpy(uncovered + c, &u4, 4);
    std::memcpy(blob + c, &bl4, 4);
    if (bl4 == 0) continue;
    const auto bits = static_cast<unsigned>(_mm_movemask_epi8(bl)) & 0xFu;
    scan.count += (bl4 * 0x01010101u) >> 24;  // the sum of its 4 bytes
    scan.first = std::min(scan.first, c + __builtin_ctz(bits));
    scan.last = c + 31 - __builtin_clz(bits);
  }
#endif
  scanCells(in, uncovered, blob, c, n, scan);
}

// The end of the run of equal owners that starts at i: the first index past i whose owner
// differs (the sentinels at the end of the array differ from every owner).
std::size_t runEnd(const int* owner, std::size_t i) {
  const int slot = owner[i];
#ifdef __SSE2__
  const __m128i s4 = _mm_set1_epi32(slot);
  for (;; i += 4) {
    const __m128i o = _mm_loadu_si128(reinterpret_cast<const __m128i*>(owner + i));
    const auto same = static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(o, s4))));
    if (same != 0xF) return i + static_cast<std::size_t>(__builtin_ctz(~same));
  }
#else
  while (owner[i] == slot) ++i;
  return i;
#endif
}

// Bit k (k < 4, k < count) set when owner[k] == s. Reads 4 owners: the sentinels at the end of
// the owner image keep the last cells' reads inside it.
unsigned ownersIn(const int* owner, int s, int count) {
  const unsigned valid = count >= 4 ? 0xFu : (1u << count) - 1u;
#ifdef __SSE2__
  const __m128i o = _mm_loadu_si128(reinterpret_cast<const __m128i*>(owner));
  const auto same =
      static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(o, _mm_set1_epi32(s)))));
#else
  unsigned same = 0;
  for (int k = 0; k < 4; ++k) same |= owner[k] == s ? 1u << k : 0u;
#endif
  return same & valid;
}

// The 3×3 neighbourhood of the label image around `centre` (row stride s) that holds
// `unvisited`: bit 3·(dy + 1) + (dx + 1). Reads one label past the neighbourhood's right
// column on each row (the label image's slack keeps the last row's read inside it).
unsigned unvisitedAround(const int* centre, int s, int unvisited) {
  const auto row3 = [&](const int* left) {
#ifdef __SSE2__
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(left));
    return static_cast<unsigned>(
               _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, _mm_set1_epi32(unvisited))))) &
           7u;
#else
    unsigned bits = 0;
    for (int k = 0; k < 3; ++k) bits |= left[k] == unvisited ? 1u << k : 0u;
    return bits;
#endif
  };
  return row3(centre - s - 1) | row3(centre - 1) << 3 | row3(centre + s - 1) << 6;
}
}  // namespace

struct BlobObjectiveSelector::Buffers {
  struct Box {
    int x0, y0, x1, y1;  // inclusive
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
    std::int64_t key;         // first 2×2 block in raster order (see label())
    int label;
    Box box;
  };

  std::shared_ptr<const Domain> domain;  // the images' geometry
  int rows{0}, cols{0}, stride{0};       // stride = cols + 2 (padded images)

  // Per cell: slot of the π_j holding it, −1: none; then kOwnerSentinels × kEndOfOwners.
  std::vector<int> owner;
  std::vector<std::uint8_t> uncovered;  // per cell: 1 inside D_x and outside π⁰
  std::vector<std::pair<int, int>> rowSpan;  // per row: first and last column of D_blob
  std::size_t blobCount{0};                  // D_blob's pixels as scanGrid() found them
  Box blobBox;                               // and their bounding box
  std::vector<std::uint8_t> blob;       // padded: D_blob (lines 14–24)
  std::vector<int> label;               // padded (and kLabelSlack more): component labels
  int nextLabel{1};                     // labels only grow: older passes never clash

  // Per slot.
  std::vector<int> slotIndex;  // objective index, −1: free
  std::vector<int> freeSlots;
  std::vector<double> slotError;  // Σ Φ (Λ* − Λ)² over the slot's cells, without h²
  // Per objective (parallel to objectives_).
  std::vector<int> objSlot;
  std::vector<Box> objBox;  // bounding box of π_j
  std::vector<double> objError;
  // The same, being rebuilt (swapped in).
  std::vector<int> keptSlot;
  std::vector<Box> keptBox;
  std::vector<Objective> kept;

  std::vector<Px> pixels, nextPixels;  // D_blob of this pass, of the next
  std::vector<Px> eroded;              // points removed by line 23
  std::vector<int> erodedOwner;         // their objective index, line 25
  std::vector<std::uint8_t> blockHolds;  // line 25: per block, whether it holds a point of Π
  std::vector<Px> componentPixels;
  std::vector<Component> components;
  std::vector<std::size_t> order;
  std::vector<std::size_t> rejected;
  std::vector<int> assigned;          // per agent: objective index
  std::vector<std::size_t> ranking;  // assignObjectives()'s buffer
  // Dense passes, per OpenCV label: the slot of its new objective (−1: rejected), the objective's
  // index and its error.
  std::vector<int> labelSlot, labelIndex;
  std::vector<double> labelError;

  std::size_t cellOf(const Px& q) const {
    return static_cast<std::size_t>(q.y) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(q.x);
  }
  int padded(int x, int y) const { return (y + 1) * stride + (x + 1); }

  void reset(const std::shared_ptr<const Domain>& d) {
    domain = d;
    rows = d->sizeY();
    cols = d->sizeX();
    stride = cols + 2;
    const auto n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    const auto np = static_cast<std::size_t>(rows + 2) * static_cast<std::size_t>(stride);
    owner.assign(n + kOwnerSentinels, -1);
    std::fill(owner.begin() + static_cast<std::ptrdiff_t>(n), owner.end(), kEndOfOwners);
    uncovered.assign(n, 0);
    rowSpan.resize(static_cast<std::size_t>(rows));
    blob.assign(np, 0);
    label.assign(np + kLabelSlack, 0);
    nextLabel = 1;
    slotIndex.clear();
    freeSlots.clear();
    slotError.clear();
    objSlot.clear();
    objBox.clear();
    objError.clear();
  }

  int allocateSlot(int index) {
    if (freeSlots.empty()) {
      slotIndex.push_back(index);
      slotError.push_back(0.0);
      return static_cast<int>(slotIndex.size()) - 1;
    }
    const int s = freeSlots.back();
    freeSlots.pop_back();
    slotIndex[static_cast<std::size_t>(s)] = index;
    return s;
  }

  void scanGrid(const CoverageMap& map, double tolerance);
  void sumSlotErrors(const CoverageMap& map);
  void listBlob();
  std::size_t release(int s, const Box& box, bool listed, Box& roi);
  void labelComponents(int originX, int originY);
  void labelDense(const Box& roi);
  void erodeRejected();
  void claimAndErodeDense(const Box& roi, const double* target, const CoverageMap& map,
                          const double* phi);
  void sortComponents();
  void assignErodedPoints();
};

// π⁰ (Section III): covered when (Λ* − Λ) ≤ 𝔗·Λ*. Row by row, the uncovered cells and D_blob
// (line 14: D_blob = D_x − Π − π⁰, the uncovered cells in no π_j) in the blob image, with
// D_blob's count, its span in each row and its bounding box.
void BlobObjectiveSelector::Buffers::scanGrid(const CoverageMap& map, double tolerance) {
  const Domain& d = map.domain();
  const double* target = d.targetData();
  const double* stored = map.storage();
  const double* inside = d.insideWeightData();
  const double scale = map.scale();
  blobCount = 0;
  blobBox = Box::empty();
  for (int r = 0; r < rows; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols);
    RowScan scan{0, cols, -1};
    const RowInput in{target + row, stored + row, inside + row, owner.data() + row, scale,
                      tolerance};
    scanRow(in, uncovered.data() + row, blob.data() + padded(0, r), cols, scan);
    rowSpan[static_cast<std::size_t>(r)] = {scan.first, scan.last};
    if (scan.count == 0) continue;
    blobCount += scan.count;
    blobBox.add(scan.first, r);
    blobBox.add(scan.last, r);
  }
}

// Per slot, the error of its cells, over the runs of one owner in raster order (Π is a few
// dozen blobs: a row holds a few runs, and the branch is taken per run, not per cell). Each
// slot's error is summed in raster order, as it has always been.
void BlobObjectiveSelector::Buffers::sumSlotErrors(const CoverageMap& map) {
  const Domain& d = map.domain();
  const double* target = d.targetData();
  const double* phi = d.phiData();
  const double* stored = map.storage();
  const double scale = map.scale();
  std::fill(slotError.begin(), slotError.end(), 0.0);
  const int* own = owner.data();
  const std::size_t n = d.cellCount();
  for (std::size_t i = 0; i < n;) {
    const int slot = own[i];
    const std::size_t a = i;
    i = runEnd(own, i);
    if (slot < 0) continue;
    double error = slotError[static_cast<std::size_t>(slot)];
    for (std::size_t k = a; k < i; ++k) {
      const double e = target[k] - scale * stored[k];
      error += phi[k] * e * e;
    }
    slotError[static_cast<std::size_t>(slot)] = error;
  }
}

// D_blob as found by scanGrid(), listed in raster order.
void BlobObjectiveSelector::Buffers::listBlob() {
  for (int y = blobBox.y0; y <= blobBox.y1; ++y) {
    const std::uint8_t* row = blob.data() + padded(0, y);
    const auto span = rowSpan[static_cast<std::size_t>(y)];
    for (int x = span.first; x <= span.second; ++x) {
      if (row[x] != 0) pixels.push_back(Px{padded(x, y), x, y});
    }
  }
}

// Releases the points of slot `s` (within `box`): the uncovered ones join D_blob (and its list
// when `listed`), widening `roi`. Returns how many joined.
//
// The box is often several times the blob (eroded points that joined it from afar), so it is
// searched 4 cells at a time (ownersIn()); the pixels come in raster order, as D_blob's list
// needs them.
std::size_t BlobObjectiveSelector::Buffers::release(int s, const Box& box, bool listed, Box& roi) {
  std::size_t joined = 0;
  for (int y = box.y0; y <= box.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(cols);
    int first = cols;
    int last = -1;
    for (int x0 = box.x0; x0 <= box.x1; x0 += 4) {
      for (unsigned found = ownersIn(owner.data() + row + x0, s, box.x1 - x0 + 1); found != 0;
           found &= found - 1) {
        const int x = x0 + __builtin_ctz(found);
        const std::size_t i = row + static_cast<std::size_t>(x);
        owner[i] = -1;
        if (!uncovered[i]) continue;
        const int p = padded(x, y);
        blob[static_cast<std::size_t>(p)] = 1;
        ++joined;
        first = std::min(first, x);
        last = x;
        if (listed) pixels.push_back(Px{p, x, y});
      }
    }
    if (last < 0) continue;
    roi.add(first, y);
    roi.add(last, y);
  }
  return joined;
}

// Line 16: the 8-connected components of the pixels listed in `pixels`, by a flood fill that
// visits those pixels only. They are numbered as cv::connectedComponentsWithStats numbers
// them on the image whose top-left pixel is (originX, originY) — OpenCV's 8-way labelling
// (Spaghetti, BBDT) scans 2×2 blocks in raster order and numbers a component by the first
// block holding one of its pixels — so that objectives are created, and get their ids, in the
// same order as with OpenCV. Centroids are those of OpenCV too: integer sums over the pixels
// relative to the origin, divided by the area.
void BlobObjectiveSelector::Buffers::labelComponents(int originX, int originY) {
  if (nextLabel > std::numeric_limits<int>::max() - static_cast<int>(pixels.size()) - 2) {
    std::fill(label.begin(), label.end(), 0);
    nextLabel = 1;
  }
  // The listed pixels are all of D_blob. They are marked with a label of their own, never
  // used before: a neighbour is an unvisited pixel of D_blob when it holds that mark, one
  // test instead of one on the blob image and one on the label image.
  const int unvisited = nextLabel++;
  int* lab = label.data();
  for (const Px& q : pixels) lab[q.p] = unvisited;
  const int s = stride;
  // The 3×3 neighbourhood, bit b = 3·(dy + 1) + (dx + 1): the 8 neighbours in raster order.
  const int offsets[9] = {-s - 1, -s, -s + 1, -1, 0, 1, s - 1, s, s + 1};
  const int dxs[9] = {-1, 0, 1, -1, 0, 1, -1, 0, 1};
  const int dys[9] = {-1, -1, -1, 0, 0, 0, 1, 1, 1};
  const std::int64_t blocksPerRow = cols / 2 + 1;
  // The queue of the breadth-first fill, whose pixels stay as the components' pixels: sized
  // once for all of D_blob (it only grows), filled through a pointer.
  if (componentPixels.size() < pixels.size()) componentPixels.resize(pixels.size());
  Px* queue = componentPixels.data();
  std::size_t tail = 0;
  components.clear();
  for (const Px& seed : pixels) {
    if (lab[seed.p] != unvisited) continue;
    const int l = nextLabel++;
    const std::size_t begin = tail;
    lab[seed.p] = l;
    queue[tail++] = seed;
    for (std::size_t head = begin; head < tail; ++head) {
      const Px px = queue[head];
      // The unvisited neighbours, taken in raster order (the fill's order, which sets the
      // order of the pixels and so of the error sums). The pixel itself is visited.
      for (unsigned around = unvisitedAround(lab + px.p, s, unvisited); around != 0;
           around &= around - 1) {
        const int k = __builtin_ctz(around);
        const int q = px.p + offsets[k];
        lab[q] = l;
        queue[tail++] = Px{q, px.x + dxs[k], px.y + dys[k]};
      }
    }
    // Its statistics, in a loop of their own (with the fill's, they do not fit the registers).
    Component c{};
    c.begin = begin;
    c.end = tail;
    c.area = tail - begin;
    c.label = l;
    c.box = Box::empty();
    c.key = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = begin; k < tail; ++k) {
      const int x = queue[k].x - originX;
      const int y = queue[k].y - originY;
      c.sumX += x;
      c.sumY += y;
      c.key = std::min(c.key, (y >> 1) * blocksPerRow + (x >> 1));
      c.box.add(x, y);
    }
    c.box = Box{c.box.x0 + originX, c.box.y0 + originY, c.box.x1 + originX, c.box.y1 + originY};
    components.push_back(c);
  }
  sortComponents();
}

void BlobObjectiveSelector::Buffers::sortComponents() {
  order.resize(components.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return components[a].key < components[b].key;
  });
}

// Line 23 on what is left of D_blob, the rejected components: a pixel stays when its 3×3
// neighbourhood is in D_blob, the image's outside counting as empty (the zero border: OpenCV's
// default border never erodes a blob that touches the image edge, docs/PLATFORM.md, OpenCV).
// Line 16 on a dense D_blob: cv::connectedComponents on the box `roi` of the padded images,
// its labels written into the label image; then, row by row over runs of one label, each
// component's area, box, coordinate sums relative to the box's origin and key, as in
// labelComponents(). Components are ordered by key, not by OpenCV's numbering, so the order
// does not depend on which labelling algorithm OpenCV picks.
void BlobObjectiveSelector::Buffers::labelDense(const Box& roi) {
  const int w = roi.x1 - roi.x0 + 1;
  const int hgt = roi.y1 - roi.y0 + 1;
  const auto step = static_cast<std::size_t>(stride);
  const std::size_t origin = static_cast<std::size_t>(padded(roi.x0, roi.y0));
  cv::Mat image(hgt, w, CV_8U, blob.data() + origin, step);
  cv::Mat labels(hgt, w, CV_32S, label.data() + origin, step * sizeof(int));
  const int n = cv::connectedComponents(image, labels, 8, CV_32S);  // 0: the background
  CV_Assert(labels.data == reinterpret_cast<uchar*>(label.data() + origin));
  const std::int64_t blocksPerRow = cols / 2 + 1;
  components.assign(static_cast<std::size_t>(std::max(n - 1, 0)), Component{});
  for (std::size_t k = 0; k < components.size(); ++k) {
    Component& c = components[k];
    c.label = static_cast<int>(k) + 1;
    c.box = Box::empty();
    c.key = std::numeric_limits<std::int64_t>::max();
  }
  for (int y = 0; y < hgt; ++y) {
    const int* row = label.data() + origin + static_cast<std::size_t>(y) * step;
    const std::int64_t rowKey = static_cast<std::int64_t>(y >> 1) * blocksPerRow;
    int x = 0;
    while (x < w) {
      const int l = row[x];
      if (l == 0) {
        ++x;
        continue;
      }
      const int a = x;
      while (x < w && row[x] == l) ++x;
      const std::int64_t len = x - a;  // the run [a, x)
      Component& c = components[static_cast<std::size_t>(l - 1)];
      c.area += static_cast<std::size_t>(len);
      c.sumX += len * (a + x - 1) / 2;
      c.sumY += len * y;
      c.key = std::min(c.key, rowKey + (a >> 1));
      c.box.add(roi.x0 + a, roi.y0 + y);
      c.box.add(roi.x0 + x - 1, roi.y0 + y);
    }
  }
  // Labels only grow: the next sparse pass must see these as older.
  nextLabel = std::max(nextLabel, n);
  sortComponents();
}

// Lines 20 and 23 after a dense pass, row by row over the box `roi`: the pixels of the new
// objectives (labelSlot ≥ 0) leave D_blob for their π_j (their error summed on the way), those
// of the rejected components are eroded as in erodeRejected(). An accepted component never
// touches a rejected one (they would be one component), so clearing the first on the way does
// not change the erosion of the second.
void BlobObjectiveSelector::Buffers::claimAndErodeDense(const Box& roi, const double* target,
                                                        const CoverageMap& map,
                                                        const double* phi) {
  const int s = stride;
  const int offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
  nextPixels.clear();
  const std::size_t firstEroded = eroded.size();
  std::fill(labelError.begin(), labelError.end(), 0.0);
  std::uint8_t* bl = blob.data();
  for (int y = roi.y0; y <= roi.y1; ++y) {
    const int prow = padded(0, y);
    const int* lrow = label.data() + prow;
    std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) +
                    static_cast<std::size_t>(roi.x0);
    for (int x = roi.x0; x <= roi.x1; ++x, ++i) {
      const int l = lrow[x];
      if (l == 0) continue;
      const int sl = labelSlot[static_cast<std::size_t>(l)];
      const int p = prow + x;
      if (sl >= 0) {
        bl[p] = 0;
        owner[i] = sl;
        const double e = target[i] - map.value(i);
        labelError[static_cast<std::size_t>(l)] += phi[i] * e * e;
        continue;
      }
      bool keep = true;
      for (const int o : offsets) keep = keep && bl[p + o] != 0;
      (keep ? nextPixels : eroded).push_back(Px{p, x, y});
    }
  }
  for (std::size_t k = firstEroded; k < eroded.size(); ++k) {
    bl[static_cast<std::size_t>(eroded[k].p)] = 0;
  }
  pixels.swap(nextPixels);
}

void BlobObjectiveSelector::Buffers::erodeRejected() {
  const int s = stride;
  const int offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
  nextPixels.clear();
  const std::size_t firstEroded = eroded.size();
  for (const std::size_t k : rejected) {
    const Component& c = components[k];
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const Px& q = componentPixels[i];
      bool keep = true;
      for (const int o : offsets) keep = keep && blob[static_cast<std::size_t>(q.p + o)] != 0;
      (keep ? nextPixels : eroded).push_back(q);
    }
  }
  for (std::size_t i = firstEroded; i < eroded.size(); ++i) {
    blob[static_cast<std::size_t>(eroded[i].p)] = 0;
  }
  pixels.swap(nextPixels);
}

// Line 25: each eroded point goes to the blob of its nearest point of Π, nearest in the exact
// Euclidean distance between cell centres, ties to the oldest objective (lowest index). Points
// are compared against Π as it was before any of them joined it.
//
// An eroded point nearly always touches Π: square rings of pixels around it, stopped once a
// ring's nearest possible point is farther than the best found, settle it in one or two rings.
// Past kPixelRings rings the search goes on over blocks of kBlock² pixels that know how many
// points of Π they hold, so that a point far from every blob costs blocks, not pixels.
namespace {
constexpr int kPixelRings = 4;
constexpr int kBlockShift = 3;
constexpr int kBlock = 1 << kBlockShift;
}  // namespace

void BlobObjectiveSelector::Buffers::assignErodedPoints() {
  erodedOwner.resize(eroded.size());
  bool blocksReady = false;
  const int blockCols = (cols + kBlock - 1) >> kBlockShift;
  const int blockRows = (rows + kBlock - 1) >> kBlockShift;
  for (std::size_t k = 0; k < eroded.size(); ++k) {
    const int x = eroded[k].x;
    const int y = eroded[k].y;
    int best = std::numeric_limits<int>::max();
    int bestIndex = -1;
    const auto consider = [&](int cx, int cy) {
      const int sl = owner[static_cast<std::size_t>(cy * cols + cx)];
      if (sl < 0) return;
      const int d2 = (cx - x) * (cx - x) + (cy - y) * (cy - y);
      const int j = slotIndex[static_cast<std::size_t>(sl)];
      if (d2 < best || (d2 == best && j < bestIndex)) {
        best = d2;
        bestIndex = j;
      }
    };
    bool settled = false;
    for (int r = 1; r <= kPixelRings; ++r) {
      if (r * r > best) {
        settled = true;
        break;
      }
      if (x - r < 0 && y - r < 0 && x + r >= cols && y + r >= rows) {
        settled = true;  // the whole image seen
        break;
      }
      const int cx0 = std::max(x - r, 0);
      const int cx1 = std::min(x + r, cols - 1);
      if (y - r >= 0) {
        for (int cx = cx0; cx <= cx1; ++cx) consider(cx, y - r);
      }
      if (y + r < rows) {
        for (int cx = cx0; cx <= cx1; ++cx) consider(cx, y + r);
      }
      const int cy0 = std::max(y - r + 1, 0);
      const int cy1 = std::min(y + r - 1, rows - 1);
      if (x - r >= 0) {
        for (int cy = cy0; cy <= cy1; ++cy) consider(x - r, cy);
      }
      if (x + r < cols) {
        for (int cy = cy0; cy <= cy1; ++cy) consider(x + r, cy);
      }
    }
    if (!settled && (kPixelRings + 1) * (kPixelRings + 1) > best) settled = true;
    if (!settled) {
      if (!blocksReady) {
        // Whether each block holds a point of Π (eroded points are not in Π yet): the AND of
        // its owners is negative when every one is −1. No branch per cell.
        blockHolds.resize(static_cast<std::size_t>(blockCols) * static_cast<std::size_t>(blockRows));
        for (int jb = 0; jb < blockRows; ++jb) {
          const int py0 = jb << kBlockShift;
          const int py1 = std::min(py0 + kBlock, rows);
          for (int i = 0; i < blockCols; ++i) {
            const int px0 = i << kBlockShift;
            const int px1 = std::min(px0 + kBlock, cols);
            int all = -1;
            for (int cy = py0; cy < py1; ++cy) {
              const int* own = owner.data() + static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols);
              for (int cx = px0; cx < px1; ++cx) all &= own[cx];
            }
            blockHolds[static_cast<std::size_t>(jb * blockCols + i)] = all >= 0 ? 1 : 0;
          }
        }
        blocksReady = true;
      }
      // The blocks are searched afresh (the pixel rings' best is kept, a valid bound): ring R
      // of blocks around the point's block holds no pixel nearer than (R − 1)·kBlock + 1.
      const int bx = x >> kBlockShift;
      const int by = y >> kBlockShift;
      const auto scanBlock = [&](int i, int jb) {
        if (blockHolds[static_cast<std::size_t>(jb * blockCols + i)] == 0) return;
        const int px0 = i << kBlockShift;
        const int py0 = jb << kBlockShift;
        const int px1 = std::min(px0 + kBlock, cols) - 1;
        const int py1 = std::min(py0 + kBlock, rows) - 1;
        const int dx = std::max({px0 - x, 0, x - px1});
        const int dy = std::max({py0 - y, 0, y - py1});
        if (dx * dx + dy * dy > best) return;
        for (int cy = py0; cy <= py1; ++cy) {
          for (int cx = px0; cx <= px1; ++cx) consider(cx, cy);
        }
      };
      for (int R = 0;; ++R) {
        const std::int64_t near = R == 0 ? 0 : static_cast<std::int64_t>(R - 1) * kBlock + 1;
        if (near * near > best) break;
        if (bx - R < 0 && by - R < 0 && bx + R >= blockCols && by + R >= blockRows) break;
        const int i0 = std::max(bx - R, 0);
        const int i1 = std::min(bx + R, blockCols - 1);
        if (by - R >= 0) {
          for (int i = i0; i <= i1; ++i) scanBlock(i, by - R);
        }
        if (R > 0 && by + R < blockRows) {
          for (int i = i0; i <= i1; ++i) scanBlock(i, by + R);
        }
        const int j0 = std::max(by - R + 1, 0);
        const int j1 = std::min(by + R - 1, blockRows - 1);
        if (R > 0 && bx - R >= 0) {
          for (int jb = j0; jb <= j1; ++jb) scanBlock(bx - R, jb);
        }
        if (R > 0 && bx + R < blockCols) {
          for (int jb = j0; jb <= j1; ++jb) scanBlock(bx + R, jb);
        }
      }
    }
    erodedOwner[k] = bestIndex;
  }
}

BlobObjectiveSelector::BlobObjectiveSelector(const ObjectiveParams& params)
    : params_(params),
      rule_(assignmentRuleFromName(params.assignment)),
      buffers_(std::make_unique<Buffers>()) {
  checkTolerance(params.tolerance, "BlobObjectiveSelector");
  if (!(params.mergeDistance >= 0.0)) {
    throw std::invalid_argument("BlobObjectiveSelector: mergeDistance=" +
                                std::to_string(params.mergeDistance) + " is negative");
  }
}

BlobObjectiveSelector::~BlobObjectiveSelector() = default;

int BlobObjectiveSelector::ownerOf(int cx, int cy) const {
  const Buffers& b = *buffers_;
  if (cx < 0 || cy < 0 || cx >= b.cols || cy >= b.rows) return -1;
  const int s = b.owner[static_cast<std::size_t>(cy * b.cols + cx)];
  return s < 0 ? -1 : b.slotIndex[static_cast<std::size_t>(s)];
}

void BlobObjectiveSelector::update(const CoverageMap& map, const std::vector<Vec2>& agents,
                                   std::vector<ObjectiveAssignment>& out) {
  Buffers& b = *buffers_;
  const Domain& d = map.domain();
  const double h = d.resolution();
  const double cellArea = d.cellArea();
  const double tolerance = params_.tolerance;

  if (b.domain != map.domainPtr()) {
    // π_j are cells of one grid: they mean nothing on another. Ids keep increasing.
    b.reset(map.domainPtr());
    objectives_.clear();
  }
  int* owner = b.owner.data();
  std::uint8_t* uncovered = b.uncovered.data();
  std::uint8_t* blob = b.blob.data();
  const double* target = d.targetData();
  const double* phi = d.phiData();

  // π⁰ (Section III) and line 14's D_blob = D_x − Π − π⁰ before the drops; the statistics of
  // every slot.
  b.scanGrid(map, tolerance);
  std::size_t blobCount = b.blobCount;
  Buffers::Box roi = b.blobBox;
  const auto boxArea = [](const Buffers::Box& box) {
    return box.x1 < box.x0 ? std::size_t{0}
                           : static_cast<std::size_t>(box.x1 - box.x0 + 1) *
                                 static_cast<std::size_t>(box.y1 - box.y0 + 1);
  };
  const auto isDense = [&](std::size_t count, const Buffers::Box& box) {
    const std::size_t area = boxArea(box);
    return area >= kDenseMinArea && count * kDenseFraction >= area;
  };
  // A sparse D_blob is worked on as a list of its pixels, in raster order.
  const bool listed = !isDense(blobCount, roi);
  b.pixels.clear();
  if (listed) b.listBlob();

  // Lines 1–5: drop ψ_j ∈ π⁰, and (docs/MODEL.md §6) objectives with nothing left to cover.
  // Lines 6–13: of two objectives closer than R, drop the younger (docs/MODEL.md §6; the paper's
  // loop as printed drops both). Oldest first, so an objective is dropped only for one that
  // stays. A dropped objective's points are released: the uncovered ones join D_blob.
  //
  // ψ_j's cell is in π_j (its centroid pixel, claimed with its blob), and π_j loses no cell
  // while it lives: an objective whose ψ_j is uncovered still has something to cover, so the
  // first test settles both, and |π_j| is still the count it had after the last update.
  b.kept.clear();
  b.keptSlot.clear();
  b.keptBox.clear();
  const double merge2 = params_.mergeDistance * params_.mergeDistance;
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    const Objective& o = objectives_[j];
    const int s = b.objSlot[j];
    const auto si = static_cast<std::size_t>(s);
    bool drop = !uncovered[d.linearIndex(o.cell.cx, o.cell.cy)];
    drop = drop || std::any_of(b.kept.begin(), b.kept.end(), [&](const Objective& k) {
             return (k.position - o.position).squaredNorm() < merge2;
           });
    if (drop) {
      blobCount += b.release(s, b.objBox[j], listed, roi);
      b.slotIndex[si] = -1;
      b.freeSlots.push_back(s);
      continue;
    }
    b.slotIndex[si] = static_cast<int>(b.kept.size());
    b.kept.push_back(o);
    b.keptSlot.push_back(s);
    b.keptBox.push_back(b.objBox[j]);
  }
  objectives_.swap(b.kept);
  b.objSlot.swap(b.keptSlot);
  b.objBox.swap(b.keptBox);
  // The error over each π_j that stays (the dropped ones' cells are released by now).
  b.sumSlotErrors(map);
  b.objError.resize(objectives_.size());
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    b.objError[j] = b.slotError[static_cast<std::size_t>(b.objSlot[j])];
  }

  // Line 14 is done (D_blob in the blob image); the first blob pass sees its bounding box.
  bool dense = !listed;

  // Lines 15–24. Each pass labels what is left of D_blob as OpenCV would on the bounding box
  // of the previous pass's rejected components (the box the original implementation eroded
  // and labelled), so that the components come in the same order.
  lastBlobPasses_ = 0;
  b.eroded.clear();
  bool more = blobCount > 0;
  while (more) {
    if (dense) {
      b.labelDense(roi);
      b.labelSlot.assign(b.components.size() + 1, -1);
      b.labelIndex.assign(b.components.size() + 1, -1);
      b.labelError.resize(b.components.size() + 1);
    } else {
      b.labelComponents(roi.x0, roi.y0);
    }
    ++lastBlobPasses_;
    b.rejected.clear();
    Buffers::Box rejectedBox = Buffers::Box::empty();
    for (const std::size_t k : b.order) {
      const Buffers::Component& c = b.components[k];
      const double area = static_cast<double>(c.area);
      const double px = static_cast<double>(c.sumX) / area;
      const double py = static_cast<double>(c.sumY) / area;
      // Pixel c spans [c − ½, c + ½) in the centroid's coordinates.
      const int col = static_cast<int>(std::floor(px + 0.5));
      const int row = static_cast<int>(std::floor(py + 0.5));
      const bool centroidInside =
          b.label[static_cast<std::size_t>(b.padded(roi.x0 + col, roi.y0 + row))] == c.label;
      if (!centroidInside) {
        b.rejected.push_back(k);
        rejectedBox.add(c.box);
        continue;
      }
      // Lines 18–19: ψ^f ∈ π^f, a new objective at the centroid (cell-centre convention:
      // pixel c is the cell whose centre is at xMin + (c + ½)·h); line 20: D_blob −= π^f.
      const int index = static_cast<int>(objectives_.size());
      const int slot = b.allocateSlot(index);
      Objective o;
      o.id = nextId_++;
      o.position = Vec2(d.geometry().xMin + (roi.x0 + px + 0.5) * h,
                        d.geometry().yMin + (roi.y0 + py + 0.5) * h);
      o.cell = CellIndex{roi.x0 + col, roi.y0 + row};
      o.born = map.time();
      o.cells = c.area;
      double error = 0.0;
      if (dense) {  // its pixels are claimed by claimAndErodeDense()
        b.labelSlot[static_cast<std::size_t>(c.label)] = slot;
        b.labelIndex[static_cast<std::size_t>(c.label)] = index;
      }
      for (std::size_t q = c.begin; !dense && q < c.end; ++q) {
        const Buffers::Px& cell = b.componentPixels[q];
        blob[static_cast<std::size_t>(cell.p)] = 0;
        const std::size_t i = b.cellOf(cell);
        owner[i] = slot;
        const double e = target[i] - map.value(i);
        error += phi[i] * e * e;
      }
      objectives_.push_back(o);
      b.objSlot.push_back(slot);
      b.objBox.push_back(c.box);
      b.objError.push_back(error);
    }
    if (dense) {
      b.claimAndErodeDense(roi, target, map, phi);
      for (std::size_t l = 1; l < b.labelIndex.size(); ++l) {
        const int j = b.labelIndex[l];
        if (j >= 0) b.objError[static_cast<std::size_t>(j)] = b.labelError[l];
      }
    }
    more = !b.rejected.empty();
    if (!more) break;  // D_blob is empty
    if (!dense) b.erodeRejected();
    roi = rejectedBox;
    dense = isDense(b.pixels.size(), roi);
  }

  // Line 25: the eroded points go to the blob of the nearest objective's point.
  if (!objectives_.empty() && !b.eroded.empty()) {
    b.assignErodedPoints();
    for (std::size_t k = 0; k < b.eroded.size(); ++k) {
      const int j = b.erodedOwner[k];
      if (j < 0) continue;
      const auto ju = static_cast<std::size_t>(j);
      const Buffers::Px& px = b.eroded[k];
      const std::size_t i = b.cellOf(px);
      owner[i] = b.objSlot[ju];
      ++objectives_[ju].cells;
      const double e = target[i] - map.value(i);
      b.objError[ju] += phi[i] * e * e;
      b.objBox[ju].add(px.x, px.y);
    }
  }

  // The error of eq. (2) over π_j, for the assignment.
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    objectives_[j].error = b.objError[j] * cellArea;
  }

  out.assign(agents.size(), ObjectiveAssignment{});
  if (objectives_.empty()) {
    // Section III: no objective (symmetry): the nearest uncovered point until it breaks.
    if (std::find(b.uncovered.begin(), b.uncovered.end(), 1) == b.uncovered.end()) return;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::optional<CellIndex> c = nearestUncoveredCell(map, tolerance, agents[i]);
      if (c) out[i].point = d.cellCentre(c->cx, c->cy);
    }
    return;
  }
  assignObjectives(rule_, agents, objectives_, b.assigned, b.ranking);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Objective& o = objectives_[static_cast<std::size_t>(b.assigned[i])];
    out[i].point = o.position;
    out[i].objectiveId = o.id;
  }
}

}  // namespace cov
