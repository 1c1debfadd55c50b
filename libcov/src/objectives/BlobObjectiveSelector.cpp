#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>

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

  std::vector<int> owner;               // per cell: slot of the π_j holding it, −1: none
  std::vector<std::uint8_t> uncovered;  // per cell: 1 inside D_x and outside π⁰
  std::vector<std::uint8_t> blob;       // padded: D_blob (lines 14–24)
  std::vector<int> label;               // padded: component label of the current pass
  int nextLabel{1};                     // labels only grow: an older label means "unvisited"

  // Per slot.
  std::vector<int> slotIndex;  // objective index, −1: free
  std::vector<int> freeSlots;
  std::vector<std::size_t> slotCells, slotUncovered;
  std::vector<double> slotError;  // Σ Φ (Λ* − Λ)² over the slot's cells, without h²
  // Per objective (parallel to objectives_).
  std::vector<int> objSlot;
  std::vector<Box> objBox;  // bounding box of π_j
  std::vector<double> objError;
  // The same, being rebuilt (swapped in).
  std::vector<int> keptSlot;
  std::vector<Box> keptBox;
  std::vector<double> keptError;
  std::vector<Objective> kept;

  std::vector<Px> pixels, nextPixels;  // D_blob of this pass, of the next
  std::vector<Px> eroded;              // points removed by line 23
  std::vector<int> erodedOwner;         // their objective index, line 25
  std::vector<int> blockCount;          // line 25: points of Π per block
  std::vector<Px> componentPixels;
  std::vector<Component> components;
  std::vector<std::size_t> order;
  std::vector<std::size_t> rejected;
  std::vector<int> assigned;  // per agent: objective index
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
    owner.assign(n, -1);
    uncovered.assign(n, 0);
    blob.assign(np, 0);
    label.assign(np, 0);
    nextLabel = 1;
    slotIndex.clear();
    freeSlots.clear();
    slotCells.clear();
    slotUncovered.clear();
    slotError.clear();
    objSlot.clear();
    objBox.clear();
    objError.clear();
  }

  int allocateSlot(int index) {
    if (freeSlots.empty()) {
      slotIndex.push_back(index);
      slotCells.push_back(0);
      slotUncovered.push_back(0);
      slotError.push_back(0.0);
      return static_cast<int>(slotIndex.size()) - 1;
    }
    const int s = freeSlots.back();
    freeSlots.pop_back();
    slotIndex[static_cast<std::size_t>(s)] = index;
    return s;
  }

  void labelComponents(int originX, int originY);
  void labelDense(const Box& roi);
  void erodeRejected();
  void claimAndErodeDense(const Box& roi, const double* target, const CoverageMap& map,
                          const double* phi);
  void sortComponents();
  void assignErodedPoints();
};

// Line 16: the 8-connected components of the pixels listed in `pixels`, by a flood fill that
// visits those pixels only. They are numbered as cv::connectedComponentsWithStats numbers
// them on the image whose top-left pixel is (originX, originY) — OpenCV's 8-way labelling
// (Spaghetti, BBDT) scans 2×2 blocks in raster order and numbers a component by the first
// block holding one of its pixels — so that objectives are created, and get their ids, in the
// same order as with OpenCV. Centroids are those of OpenCV too: integer sums over the pixels
// relative to the origin, divided by the area.
void BlobObjectiveSelector::Buffers::labelComponents(int originX, int originY) {
  if (nextLabel > std::numeric_limits<int>::max() - static_cast<int>(pixels.size()) - 1) {
    std::fill(label.begin(), label.end(), 0);
    nextLabel = 1;
  }
  const int first = nextLabel;
  const int s = stride;
  const int offsets[8] = {-s - 1, -s, -s + 1, -1, 1, s - 1, s, s + 1};
  const std::int64_t blocksPerRow = cols / 2 + 1;
  componentPixels.clear();
  components.clear();
  const int dxs[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
  const int dys[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
  for (const Px& seed : pixels) {
    if (label[static_cast<std::size_t>(seed.p)] >= first) continue;
    Component c{};
    c.begin = componentPixels.size();
    c.label = nextLabel++;
    c.box = Box::empty();
    c.key = std::numeric_limits<std::int64_t>::max();
    label[static_cast<std::size_t>(seed.p)] = c.label;
    componentPixels.push_back(seed);
    // Breadth first, the component's pixels being the queue.
    for (std::size_t head = c.begin; head < componentPixels.size(); ++head) {
      const Px px = componentPixels[head];
      const int x = px.x;
      const int y = px.y;
      c.sumX += x - originX;
      c.sumY += y - originY;
      c.key = std::min(c.key, ((y - originY) >> 1) * blocksPerRow + ((x - originX) >> 1));
      c.box.add(x, y);
      for (int k = 0; k < 8; ++k) {
        const int q = px.p + offsets[k];
        if (blob[static_cast<std::size_t>(q)] == 0 || label[static_cast<std::size_t>(q)] >= first) {
          continue;
        }
        label[static_cast<std::size_t>(q)] = c.label;
        componentPixels.push_back(Px{q, x + dxs[k], y + dys[k]});
      }
    }
    c.end = componentPixels.size();
    c.area = c.end - c.begin;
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
// default border never erodes a blob that touches the image edge, PLATFORM-NOTES, OpenCV).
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
        // How many points of Π each block holds (eroded points are not in Π yet).
        blockCount.assign(static_cast<std::size_t>(blockCols) * static_cast<std::size_t>(blockRows),
                          0);
        for (int cy = 0; cy < rows; ++cy) {
          const int* own = owner.data() + static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols);
          int* counts = blockCount.data() + static_cast<std::size_t>(cy >> kBlockShift) *
                                                static_cast<std::size_t>(blockCols);
          for (int cx = 0; cx < cols; ++cx) counts[cx >> kBlockShift] += own[cx] >= 0 ? 1 : 0;
        }
        blocksReady = true;
      }
      // The blocks are searched afresh (the pixel rings' best is kept, a valid bound): ring R
      // of blocks around the point's block holds no pixel nearer than (R − 1)·kBlock + 1.
      const int bx = x >> kBlockShift;
      const int by = y >> kBlockShift;
      const auto scanBlock = [&](int i, int jb) {
        if (blockCount[static_cast<std::size_t>(jb * blockCols + i)] == 0) return;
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
  if (!(params.tolerance >= 0.0 && params.tolerance <= 1.0)) {
    throw std::invalid_argument("BlobObjectiveSelector: tolerance=" +
                                std::to_string(params.tolerance) + " is outside [0, 1]");
  }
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
  const int rows = b.rows;
  const int cols = b.cols;
  int* owner = b.owner.data();
  std::uint8_t* uncovered = b.uncovered.data();
  std::uint8_t* blob = b.blob.data();
  const std::uint8_t* mask = d.maskData();
  const double* target = d.targetData();
  const double* phi = d.phiData();

  // π⁰ (Section III): covered when (Λ* − Λ) ≤ 𝔗·Λ*. In the same pass: per slot, its cells, how
  // many are still uncovered and their error; the uncovered cells in no π_j start D_blob (line
  // 14: D_blob = D_x − Π − π⁰), in the blob image, with their count and bounding box.
  std::fill(b.slotCells.begin(), b.slotCells.end(), 0);
  std::fill(b.slotUncovered.begin(), b.slotUncovered.end(), 0);
  std::fill(b.slotError.begin(), b.slotError.end(), 0.0);
  b.pixels.clear();
  std::size_t uncoveredCount = 0;
  std::size_t blobCount = 0;
  Buffers::Box roi = Buffers::Box::empty();
  for (int r = 0; r < rows; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols);
    std::uint8_t* brow = blob + b.padded(0, r);
    const std::size_t before = blobCount;
    int first = cols;
    int last = -1;
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = row + static_cast<std::size_t>(c);
      // As isUncovered(), with the domain's arrays hoisted out of the loop.
      const double e = target[i] - map.value(i);
      const bool u = mask[i] != 0 && e > tolerance * target[i];
      uncovered[i] = u ? 1 : 0;
      uncoveredCount += u ? 1 : 0;
      const int s = owner[i];
      if (s >= 0) {
        const auto si = static_cast<std::size_t>(s);
        ++b.slotCells[si];
        b.slotUncovered[si] += u ? 1 : 0;
        b.slotError[si] += phi[i] * e * e;
      } else if (u) {
        brow[c] = 1;
        ++blobCount;
        first = std::min(first, c);
        last = c;
      }
    }
    if (blobCount != before) {
      roi.add(first, r);
      roi.add(last, r);
    }
  }
  // A sparse D_blob is worked on as a list of its pixels, in raster order.
  const auto boxArea = [](const Buffers::Box& box) {
    return box.x1 < box.x0 ? std::size_t{0}
                           : static_cast<std::size_t>(box.x1 - box.x0 + 1) *
                                 static_cast<std::size_t>(box.y1 - box.y0 + 1);
  };
  const auto isDense = [&](std::size_t count, const Buffers::Box& box) {
    const std::size_t area = boxArea(box);
    return area >= kDenseMinArea && count * kDenseFraction >= area;
  };
  const bool listed = !isDense(blobCount, roi);
  if (listed && blobCount > 0) {
    for (int y = roi.y0; y <= roi.y1; ++y) {
      const std::uint8_t* brow = blob + b.padded(0, y);
      for (int x = roi.x0; x <= roi.x1; ++x) {
        if (brow[x] != 0) b.pixels.push_back(Buffers::Px{b.padded(x, y), x, y});
      }
    }
  }

  // Lines 1–5: drop ψ_j ∈ π⁰, and (MODEL-NOTES §6) objectives with nothing left to cover.
  // Lines 6–13: of two objectives closer than R, drop the younger (MODEL-NOTES §6; the paper's
  // loop as printed drops both). Oldest first, so an objective is dropped only for one that
  // stays. A dropped objective's points are released: the uncovered ones join D_blob.
  b.kept.clear();
  b.keptSlot.clear();
  b.keptBox.clear();
  b.keptError.clear();
  const double merge2 = params_.mergeDistance * params_.mergeDistance;
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    const Objective& o = objectives_[j];
    const int s = b.objSlot[j];
    const auto si = static_cast<std::size_t>(s);
    bool drop = !uncovered[d.linearIndex(o.cell.cx, o.cell.cy)] || b.slotUncovered[si] == 0;
    drop = drop || std::any_of(b.kept.begin(), b.kept.end(), [&](const Objective& k) {
             return (k.position - o.position).squaredNorm() < merge2;
           });
    if (drop) {
      const Buffers::Box& box = b.objBox[j];
      for (int y = box.y0; y <= box.y1; ++y) {
        for (int x = box.x0; x <= box.x1; ++x) {
          const std::size_t i = static_cast<std::size_t>(y * cols + x);
          if (owner[i] != s) continue;
          owner[i] = -1;
          if (!uncovered[i]) continue;
          const int pi = b.padded(x, y);
          blob[static_cast<std::size_t>(pi)] = 1;
          ++blobCount;
          roi.add(x, y);
          if (listed) b.pixels.push_back(Buffers::Px{pi, x, y});
        }
      }
      b.slotIndex[si] = -1;
      b.freeSlots.push_back(s);
      continue;
    }
    b.slotIndex[si] = static_cast<int>(b.kept.size());
    b.kept.push_back(o);
    b.kept.back().cells = b.slotCells[si];
    b.keptSlot.push_back(s);
    b.keptBox.push_back(b.objBox[j]);
    b.keptError.push_back(b.slotError[si]);
  }
  objectives_.swap(b.kept);
  b.objSlot.swap(b.keptSlot);
  b.objBox.swap(b.keptBox);
  b.objError.swap(b.keptError);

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
    if (uncoveredCount == 0) return;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::optional<CellIndex> c = nearestUncoveredCell(map, tolerance, agents[i]);
      if (c) out[i].point = d.cellCentre(c->cx, c->cy);
    }
    return;
  }
  assignObjectives(rule_, agents, objectives_, b.assigned);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Objective& o = objectives_[static_cast<std::size_t>(b.assigned[i])];
    out[i].point = o.position;
    out[i].objectiveId = o.id;
  }
}

}  // namespace cov
