// BlobLabelling (BlobObjectiveSelector.h): line 16 of Algorithm 1 by a flood fill (sparse) and
// by OpenCV (dense) gives the same objectives, owners and errors, and both equal a plain
// reading of Algorithm 1 written here, on random masks around and above the size where the
// automatic choice turns to OpenCV.
#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>
#include <gtest/gtest.h>
#include <helpers/MapBuilders.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace cov {
namespace {

constexpr double kTarget = 50.0;  // Λ*; 𝔗 = 0.2: Λ < 40 is uncovered
// Uncovered values with integer errors (Λ* − Λ)² = 2500, 1600, 900, 400: with Φ = 1 and h = 1
// every error sum is exact in any order, so the paths' errors compare bit for bit.
constexpr double kUncovered[] = {0.0, 10.0, 20.0, 30.0};

enum class Pattern { noise, rectangles, diagonals };

struct Case {
  int cols, rows;
  Pattern pattern;
  double fill;  // the fraction of the grid drawn uncovered (before overlaps)
  std::uint32_t seed;
};

std::string describe(const Case& c) {
  const char* names[] = {"noise", "rectangles", "diagonals"};
  return std::to_string(c.cols) + "x" + std::to_string(c.rows) + " " +
         names[static_cast<int>(c.pattern)] + " fill " + std::to_string(c.fill) + " seed " +
         std::to_string(c.seed);
}

// A draw in [0, n) (mt19937's output is specified; the standard distributions are not).
int draw(std::mt19937& rng, int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); }

double uncoveredValue(std::mt19937& rng) { return kUncovered[draw(rng, 4)]; }

// Covered cells at Λ* or at Λ* − 𝔗·Λ* (covered at equality); uncovered cells drawn by pattern:
//   noise:      each cell with probability `fill` (many 1-pixel and diagonal contacts);
//   rectangles: rectangles of 1 to 20 cells a side anywhere, cut by the grid's edges;
//   diagonals:  diagonal runs and checkerboard patches, connected by corners only, so
//               4-connectivity would split what 8-connectivity joins.
std::vector<double> randomValues(const Domain& d, Pattern pattern, double fill, std::mt19937& rng) {
  const int cols = d.sizeX();
  const int rows = d.sizeY();
  std::vector<double> v(d.cellCount());
  for (double& x : v) x = draw(rng, 2) == 0 ? kTarget : kTarget - 10.0;
  const auto set = [&](int cx, int cy) {
    if (cx >= 0 && cy >= 0 && cx < cols && cy < rows)
      v[d.linearIndex(cx, cy)] = uncoveredValue(rng);
  };
  const double cells = fill * static_cast<double>(d.cellCount());
  switch (pattern) {
    case Pattern::noise:
      for (int cy = 0; cy < rows; ++cy) {
        for (int cx = 0; cx < cols; ++cx) {
          if (static_cast<double>(rng()) < fill * 4294967296.0) set(cx, cy);
        }
      }
      break;
    case Pattern::rectangles:
      for (double drawn = 0.0; drawn < cells;) {
        const int w = 1 + draw(rng, 20);
        const int h = 1 + draw(rng, 20);
        const int x0 = draw(rng, cols + w) - w / 2;
        const int y0 = draw(rng, rows + h) - h / 2;
        for (int cy = y0; cy < y0 + h; ++cy) {
          for (int cx = x0; cx < x0 + w; ++cx) set(cx, cy);
        }
        drawn += w * h;
      }
      break;
    case Pattern::diagonals:
      for (double drawn = 0.0; drawn < cells;) {
        const int x0 = draw(rng, cols);
        const int y0 = draw(rng, rows);
        const int n = 2 + draw(rng, 24);
        if (draw(rng, 2) == 0) {
          const int dy = draw(rng, 2) == 0 ? 1 : -1;
          for (int k = 0; k < n; ++k) set(x0 + k, y0 + dy * k);
          drawn += n;
        } else {
          for (int cy = y0; cy < y0 + n; ++cy) {
            for (int cx = x0 + (cy - y0) % 2; cx < x0 + n; cx += 2) set(cx, cy);
          }
          drawn += n * n / 2;
        }
      }
      break;
  }
  return v;
}

// ---- A plain reading of Algorithm 1 from an empty Ψ (docs/MODEL.md §6) ----------------------

struct Expected {
  std::vector<Objective> objectives;
  std::vector<int> owner;  // per cell: objective index, −1: none
  int passes{0};
};

struct Region {
  std::vector<int> cells;  // linear indices
  int x0, y0, x1, y1;      // bounding box
};

// The 8-connected components of `in` (1 = in D_blob), in raster order of their first cell.
std::vector<Region> components8(const std::vector<char>& in, int cols, int rows) {
  std::vector<char> seen(in.size(), 0);
  std::vector<Region> regions;
  for (int start = 0; start < cols * rows; ++start) {
    if (!in[static_cast<std::size_t>(start)] || seen[static_cast<std::size_t>(start)]) continue;
    Region r{{start}, cols, rows, -1, -1};
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
      const int x = r.cells[k] % cols;
      const int y = r.cells[k] / cols;
      r.x0 = std::min(r.x0, x);
      r.y0 = std::min(r.y0, y);
      r.x1 = std::max(r.x1, x);
      r.y1 = std::max(r.y1, y);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= cols || ny >= rows) continue;
          const auto q = static_cast<std::size_t>(ny * cols + nx);
          if (!in[q] || seen[q]) continue;
          seen[q] = 1;
          r.cells.push_back(static_cast<int>(q));
        }
      }
    }
    regions.push_back(r);
  }
  return regions;
}

Expected referenceAlgorithm1(const CoverageMap& map, double tolerance) {
  const Domain& d = map.domain();
  const int cols = d.sizeX();
  const int rows = d.sizeY();
  Expected ex;
  ex.owner.assign(d.cellCount(), -1);
  // Line 14 with Ψ empty: D_blob = the uncovered cells; the first pass sees their box.
  std::vector<char> blob(d.cellCount(), 0);
  int x0 = cols, y0 = rows, x1 = -1, y1 = -1;
  for (int i = 0; i < cols * rows; ++i) {
    if (!isUncovered(map, static_cast<std::size_t>(i), tolerance)) continue;
    blob[static_cast<std::size_t>(i)] = 1;
    x0 = std::min(x0, i % cols);
    y0 = std::min(y0, i / cols);
    x1 = std::max(x1, i % cols);
    y1 = std::max(y1, i / cols);
  }
  std::vector<int> eroded;
  bool more = x1 >= 0;
  while (more) {  // line 15
    // Line 16, numbered as OpenCV numbers them on the pass's box: by the first 2×2 block (from
    // the box's corner, in raster order) that holds one of their cells.
    std::vector<Region> regions = components8(blob, cols, rows);
    const auto firstBlock = [&](const Region& r) {
      std::pair<int, int> best{rows, cols};
      for (const int i : r.cells) best = std::min(best, {(i / cols - y0) / 2, (i % cols - x0) / 2});
      return best;
    };
    std::sort(regions.begin(), regions.end(),
              [&](const Region& a, const Region& b) { return firstBlock(a) < firstBlock(b); });
    ++ex.passes;
    int rx0 = cols, ry0 = rows, rx1 = -1, ry1 = -1;
    std::vector<int> rejected;
    for (const Region& r : regions) {  // lines 17–22
      std::int64_t sumX = 0, sumY = 0;
      for (const int i : r.cells) {
        sumX += i % cols - x0;
        sumY += i / cols - y0;
      }
      const double area = static_cast<double>(r.cells.size());
      const double px = static_cast<double>(sumX) / area;
      const double py = static_cast<double>(sumY) / area;
      const int centroid = (y0 + static_cast<int>(std::floor(py + 0.5))) * cols + x0 +
                           static_cast<int>(std::floor(px + 0.5));
      if (std::find(r.cells.begin(), r.cells.end(), centroid) == r.cells.end()) {
        rejected.insert(rejected.end(), r.cells.begin(), r.cells.end());
        rx0 = std::min(rx0, r.x0);
        ry0 = std::min(ry0, r.y0);
        rx1 = std::max(rx1, r.x1);
        ry1 = std::max(ry1, r.y1);
        continue;
      }
      Objective o;
      o.id = static_cast<int>(ex.objectives.size());
      o.position = Vec2(d.geometry().xMin + (x0 + px + 0.5) * d.resolution(),
                        d.geometry().yMin + (y0 + py + 0.5) * d.resolution());
      o.cell = CellIndex{centroid % cols, centroid / cols};
      o.born = map.time();
      for (const int i : r.cells) {
        ex.owner[static_cast<std::size_t>(i)] = o.id;
        blob[static_cast<std::size_t>(i)] = 0;  // line 20
      }
      ex.objectives.push_back(o);
    }
    more = !rejected.empty();
    if (!more) break;
    // Line 23: 3×3 erosion, the grid's outside empty (docs/MODEL.md §6).
    std::vector<int> removed;
    for (const int i : rejected) {
      const int x = i % cols;
      const int y = i / cols;
      bool keep = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          keep = keep && nx >= 0 && ny >= 0 && nx < cols && ny < rows &&
                 blob[static_cast<std::size_t>(ny * cols + nx)];
        }
      }
      if (!keep) removed.push_back(i);
    }
    for (const int i : removed) blob[static_cast<std::size_t>(i)] = 0;
    eroded.insert(eroded.end(), removed.begin(), removed.end());
    x0 = rx0;
    y0 = ry0;
  }
  // Line 25: each eroded point to the objective of its nearest point of Π (Π before any of
  // them joined), ties to the lowest index.
  std::vector<int> pi;
  for (int i = 0; i < cols * rows; ++i) {
    if (ex.owner[static_cast<std::size_t>(i)] >= 0) pi.push_back(i);
  }
  std::vector<int> joins(eroded.size(), -1);
  for (std::size_t k = 0; k < eroded.size(); ++k) {
    const int x = eroded[k] % cols;
    const int y = eroded[k] / cols;
    int best = std::numeric_limits<int>::max();
    for (const int i : pi) {
      const int d2 = (i % cols - x) * (i % cols - x) + (i / cols - y) * (i / cols - y);
      const int j = ex.owner[static_cast<std::size_t>(i)];
      if (d2 < best || (d2 == best && j < joins[k])) {
        best = d2;
        joins[k] = j;
      }
    }
  }
  for (std::size_t k = 0; k < eroded.size(); ++k) {
    ex.owner[static_cast<std::size_t>(eroded[k])] = joins[k];
  }
  // |π_j| and the error of eq. (2) over π_j, Σ Φ (Λ* − Λ)² h².
  for (int i = 0; i < cols * rows; ++i) {
    const int j = ex.owner[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    Objective& o = ex.objectives[static_cast<std::size_t>(j)];
    ++o.cells;
    const auto ci = static_cast<std::size_t>(i);
    const double e = d.target(ci) - map.value(ci);
    o.error += d.phi(ci) * e * e;
  }
  for (Objective& o : ex.objectives) o.error *= d.cellArea();
  return ex;
}

// ---- Comparisons ------------------------------------------------------------------------

void expectSameObjectives(const std::vector<Objective>& expected,
                          const std::vector<Objective>& actual, const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const Objective& e = expected[j];
    const Objective& a = actual[j];
    EXPECT_EQ(e.id, a.id) << what << ", objective " << j;
    EXPECT_EQ(e.position, a.position) << what << ", objective " << j;
    EXPECT_EQ(e.cell, a.cell) << what << ", objective " << j;
    EXPECT_EQ(e.cells, a.cells) << what << ", objective " << j;
    EXPECT_EQ(e.error, a.error) << what << ", objective " << j;
    EXPECT_EQ(e.born, a.born) << what << ", objective " << j;
  }
}

std::vector<int> ownersOf(const BlobObjectiveSelector& s, const Domain& d) {
  std::vector<int> owner(d.cellCount());
  for (int cy = 0; cy < d.sizeY(); ++cy) {
    for (int cx = 0; cx < d.sizeX(); ++cx) owner[d.linearIndex(cx, cy)] = s.ownerOf(cx, cy);
  }
  return owner;
}

// The owners of every cell, the first difference and their number reported.
void expectSameOwners(const std::vector<int>& expected, const std::vector<int>& actual,
                      const Domain& d, const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  std::size_t differ = 0;
  std::size_t first = 0;
  for (std::size_t i = expected.size(); i-- > 0;) {
    if (expected[i] == actual[i]) continue;
    ++differ;
    first = i;
  }
  EXPECT_EQ(differ, 0u) << what << ": owners differ on " << differ << " cells, first ("
                        << first % static_cast<std::size_t>(d.sizeX()) << ", "
                        << first / static_cast<std::size_t>(d.sizeX()) << "): " << expected[first]
                        << " vs " << actual[first];
}

void expectSameAssignments(const std::vector<ObjectiveAssignment>& expected,
                           const std::vector<ObjectiveAssignment>& actual,
                           const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].objectiveId, actual[i].objectiveId) << what << ", agent " << i;
    EXPECT_EQ(expected[i].point, actual[i].point) << what << ", agent " << i;
  }
}

std::vector<Case> cases() {
  // Boxes below (40×30, 63×65 = 4095), at (64×64) and above (100×100, 130×90) 4096 cells.
  const int sizes[][2] = {{40, 30}, {63, 65}, {64, 64}, {100, 100}, {130, 90}};
  const double fills[] = {0.03, 0.12, 0.3, 0.6, 0.9};
  std::vector<Case> all;
  std::uint32_t seed = 1;
  for (const auto& size : sizes) {
    for (const Pattern p : {Pattern::noise, Pattern::rectangles, Pattern::diagonals}) {
      for (const double fill : fills) all.push_back(Case{size[0], size[1], p, fill, seed++});
    }
  }
  return all;
}

TEST(BlobLabelling, SparseDenseAndAPlainReadingOfAlgorithm1Agree) {
  const ObjectiveParams params;
  const std::vector<Vec2> agents{Vec2(0.5, 0.5), Vec2(30.0, 20.0), Vec2(200.0, -50.0)};
  int denseCases = 0;
  int objectivesSeen = 0;
  int erosionsSeen = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(describe(c));
    std::mt19937 rng(c.seed);
    auto d = test::squareDomain(c.cols, c.rows, kTarget);
    std::vector<double> v = randomValues(*d, c.pattern, c.fill, rng);
    const CoverageMap first = test::mapWith(d, v, 1.0);

    BlobObjectiveSelector automatic{params};
    BlobObjectiveSelector sparse{params, BlobLabelling::sparse};
    BlobObjectiveSelector dense{params, BlobLabelling::dense};
    std::vector<ObjectiveAssignment> outAuto, outSparse, outDense;
    automatic.update(first, agents, outAuto);
    sparse.update(first, agents, outSparse);
    dense.update(first, agents, outDense);

    const Expected ex = referenceAlgorithm1(first, params.tolerance);
    objectivesSeen += static_cast<int>(ex.objectives.size());
    erosionsSeen += ex.passes - 1;
    for (const auto* s : {&automatic, &sparse, &dense}) {
      const std::string what = s == &automatic ? "automatic" : s == &sparse ? "sparse" : "dense";
      expectSameObjectives(ex.objectives, s->objectives(), what);
      expectSameOwners(ex.owner, ownersOf(*s, *d), *d, what);
      EXPECT_EQ(ex.passes, s->lastBlobPasses()) << what;
    }
    EXPECT_EQ(sparse.lastDensePasses(), 0);
    EXPECT_EQ(dense.lastDensePasses(), dense.lastBlobPasses());
    denseCases += automatic.lastDensePasses() > 0 ? 1 : 0;
    expectSameAssignments(outAuto, outSparse, "sparse");
    expectSameAssignments(outAuto, outDense, "dense");

    // An update on a changed map: a third of the uncovered cells covered, new ones uncovered.
    // Objectives are dropped (covered, or closer than R), their points released, new blobs
    // found among the old ones: the three still agree.
    for (double& x : v) {
      if (x < 40.0 && draw(rng, 3) == 0) x = kTarget;
      if (x >= 40.0 && draw(rng, 10) == 0) x = uncoveredValue(rng);
    }
    const CoverageMap second = test::mapWith(d, v, 2.0);
    automatic.update(second, agents, outAuto);
    sparse.update(second, agents, outSparse);
    dense.update(second, agents, outDense);
    expectSameObjectives(automatic.objectives(), sparse.objectives(), "sparse, second update");
    expectSameObjectives(automatic.objectives(), dense.objectives(), "dense, second update");
    expectSameOwners(ownersOf(automatic, *d), ownersOf(sparse, *d), *d, "sparse, second update");
    expectSameOwners(ownersOf(automatic, *d), ownersOf(dense, *d), *d, "dense, second update");
    expectSameAssignments(outAuto, outSparse, "sparse, second update");
    expectSameAssignments(outAuto, outDense, "dense, second update");
    if (HasFailure()) return;  // one case's report is enough
  }
  // The cases reach both sides of the automatic choice (OpenCV labelled some of its passes in
  // these cases, none in the others), and they erode.
  EXPECT_GE(denseCases, 10);
  EXPECT_LE(denseCases, 60);
  EXPECT_GE(objectivesSeen, 500);
  EXPECT_GE(erosionsSeen, 30);
}

}  // namespace
}  // namespace cov
