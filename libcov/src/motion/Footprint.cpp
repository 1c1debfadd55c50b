#include <cov/action/LineOfSight.h>
#include <cov/motion/Footprint.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/Lanes.h"

namespace cov {

namespace {

// Columns (or rows) whose cell centre lo + (c + 0.5)h lies in [a, b], clipped to [0, n).
inline void cellRange(double a, double b, double lo, double h, int n, int& first, int& last) {
  first = std::max(0, static_cast<int>(std::ceil((a - lo) / h - 0.5)));
  last = std::min(n - 1, static_cast<int>(std::floor((b - lo) / h - 0.5)));
}

// The raw sums of one pass. With uniform fields (Domain::uniformFields()) Φ and Λ* leave the
// cell loop: Σ Φσ(Λ*−Λ) = Φ(Λ*·Σσ − s·Σσm), and the same for the gradient's sums.
struct Sums {
  double sigma{0.0};        // Σ σ
  double err{0.0};          // Σ Φσ(Λ*−Λ)
  double rel{0.0};          // Σ Φσ(Λ*−Λ)/Λ*
  double gx{0.0}, gy{0.0};  // Σ Φ(Λ*−Λ)·g(ρ²)·(x − p)
  int cells{0};
};

// ⌈x⌉ and ⌊x⌋ for |x| < 2³¹ without a call (SSE2 has no rounding instruction).
int floorToInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}
int ceilToInt(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i ? 1 : 0);
}

// The bounding box of the disk, clipped to the grid.
struct Box {
  int x0, y0, x1, y1;  // inclusive
};

// What one pass reads and writes.
struct Pass {
  const Domain& d;
  const double* m;  // the map's storage M, Λ = scale·M
  double scale;
  Vec2 p;
  double radius;
  Box box;
  double* out;           // σ over the box, row-major
  const double* weight;  // the cells' weights over the box (line of sight), or the mask
};

// 1 where ρ² ≤ 1, 0 beyond the rim, by arithmetic. Beyond the rim ρ² − 1 ≥ 2⁻⁵² (the spacing
// of doubles at 1), so (1 − ρ²)·1e300 + 1 < −1e280 and clamps to 0; within it the value is
// ≥ 1 and clamps to 1.
template <class V>
COV_LANES_INLINE V withinRim(V rho2) {
  return lanes::min(lanes::max((1.0 - rho2) * 1e300 + 1.0, V{}), lanes::splat<V>(1.0));
}

// σ(ρ²) and g(ρ²) on a group of cells; 0 beyond the rim (ActionShape's contract).
// QuadraticShape's σ = 3(1 − ρ²)² (eq. 19) and g = 12(1 − ρ²), on lanes (the unit tests
// compare them with its virtual functions).
template <class V>
COV_LANES_INLINE V sigmaOf(const QuadraticShape&, V rho2) {
  const V u = lanes::max(1.0 - rho2, V{});
  return 3.0 * u * u;
}
template <class V>
COV_LANES_INLINE V gradientOf(const QuadraticShape&, V rho2) {
  return 12.0 * lanes::max(1.0 - rho2, V{});
}
template <class V>
COV_LANES_INLINE V sigmaOf(const DiskShape&, V rho2) {
  return withinRim(rho2);
}
template <class V>
COV_LANES_INLINE V gradientOf(const DiskShape&, V) {
  return V{};
}
// Any other shape, through its virtual functions (a call per cell).
template <class V>
COV_LANES_INLINE V sigmaOf(const ActionShape& s, V rho2) {
  for (int j = 0; j < lanes::width<V>; ++j) rho2[j] = s.value(rho2[j]);
  return rho2;
}
template <class V>
COV_LANES_INLINE V gradientOf(const ActionShape& s, V rho2) {
  for (int j = 0; j < lanes::width<V>; ++j) rho2[j] = s.gradientFactor(rho2[j]);
  return rho2;
}

// The running sums, lane by lane. Uniform fields: a = Σσ, b = Σσm, gx = Σ g(x−p),
// gxm = Σ g·m(x−p), and the same in y. Otherwise: a = Σσ, b = Σ wσ, c = Σ wσ/Λ*,
// gx = Σ w·g(x−p), gy = Σ w·g(y−p), with w = Φ(Λ* − Λ).
template <class V>
struct Acc {
  V a{}, b{}, c{}, gx{}, gy{}, gxm{}, gym{}, cells{};
};

// One group of cells: adds to the sums and returns σ. The fields' lanes are read only when
// they are not uniform.
template <bool Uniform, bool CountCells, class V, class Shape>
COV_LANES_INLINE V group(Acc<V>& s, const Shape& shape, V dx, double dy, double dy2, double invR2,
                         double scale, V in, V mi, V phiI, V targetI, V invTargetI) {
  const V rho2 = dx * dx * invR2 + dy2;
  const V sv = sigmaOf(shape, rho2) * in;
  const V gf = gradientOf(shape, rho2) * in;
  s.a += sv;
  if constexpr (Uniform) {
    // Λ = 0 outside D_x (M is never written there), so σm needs no mask.
    s.b += sv * mi;
    s.gx += gf * dx;
    s.gy += gf * dy;
    const V gm = gf * mi;
    s.gxm += gm * dx;
    s.gym += gm * dy;
  } else {
    const V w = phiI * (targetI - scale * mi);
    s.b += w * sv;
    s.c += w * sv * invTargetI;
    s.gx += w * gf * dx;
    s.gy += w * gf * dy;
  }
  if constexpr (CountCells) s.cells += withinRim(rho2) * in;
  return sv;
}

// The pass over the disk's bounding box, templated on the lanes, on whether the fields are
// uniform and every cell inside, and on the shape (a final shape class's σ and g inline into
// the loop). Every cell of the box is written (the patch needs no clearing pass), and the
// cells of each row within R of p, give or take a cell, are visited (σ = g = 0 beyond the
// rim). Cost: ~πR²/h² cells in groups of width<V>, ~25 vector operations a group (uniform
// fields; ~30 with Φ and Λ* read per cell), and ~30 operations a row.
template <class V, bool Uniform, bool FullMask, class Shape>
COV_LANES_INLINE void accumulateRows(const Pass& q, const Shape& shape, Sums& out) {
  constexpr int W = lanes::width<V>;
  const Domain& d = q.d;
  const auto& g = d.geometry();
  const double h = g.resolution;
  const double invH = 1.0 / h;
  const double invR2 = 1.0 / (q.radius * q.radius);
  const double* phi = d.phiData();
  const double* invTarget = d.inverseTargetData();
  const double* target = d.targetData();
  const double* inside = d.insideWeightData();
  const int n = q.box.x1 - q.box.x0 + 1;
  const V step = lanes::iota<V>() * h;
  const double dx0 = g.xMin + (q.box.x0 + 0.5) * h - q.p.x();
  Acc<V> s;
  int rowCells = 0;  // FullMask: cells within R, counted row by row
  double* row = q.out;
  for (int cy = q.box.y0; cy <= q.box.y1; ++cy, row += n) {
    const double dy = g.yMin + (cy + 0.5) * h - q.p.y();
    const double dy2 = dy * dy * invR2;
    // The row's cells within R: |dx0 + k·h| ≤ R·sqrt(1 − dy²/R²), widened by a cell on each
    // side (truncation is not floor for negative values); the shape's cut at the rim does the
    // exact selection. The rest of the patch row is zero. ~30 operations a row.
    const double half = dy2 < 1.0 ? q.radius * std::sqrt(1.0 - dy2) * invH : -1.0;
    const double centre = -dx0 * invH;  // p in the row's column coordinate k
    int k0 = static_cast<int>(centre - half) - 1;
    int k1 = static_cast<int>(centre + half) + 2;  // one past the last
    k0 = k0 < 0 ? 0 : k0;
    k1 = k1 > n ? n : k1;
    if (half < 0.0 || k1 <= k0) k0 = k1 = n;
    if constexpr (FullMask) {
      // Every cell is in D_x: the row's cells within R are the run k ∈ [⌈c − half⌉, ⌊c + half⌋]
      // on the box, counted here instead of by a test in every group.
      if (half >= 0.0) {
        const int lo = std::max(0, ceilToInt(centre - half));
        const int hi = std::min(n - 1, floorToInt(centre + half));
        rowCells += hi >= lo ? hi - lo + 1 : 0;
      }
    }
    // Zeros either side of the span, in whole groups where the row is wide enough (a group
    // that overlaps the span is overwritten by the span's groups below).
    if (n >= W) {
      int z = 0;
      for (; z + W <= k0; z += W) lanes::store(row + z, V{});
      if (z < k0) lanes::store(row + std::max(0, k0 - W), V{});
      z = k1;
      for (; z + W <= n; z += W) lanes::store(row + z, V{});
      if (z < n) lanes::store(row + n - W, V{});
    } else {
      for (int k = 0; k < k0; ++k) row[k] = 0.0;
      for (int k = k1; k < n; ++k) row[k] = 0.0;
    }
    const std::size_t first = d.linearIndex(q.box.x0, cy);
    // The row's weights: the mask, or the line of sight's over the box (docs/MODEL.md §10).
    const double* inRow =
        q.weight ? q.weight + static_cast<std::size_t>(cy - q.box.y0) * n : inside + first;
    // The group of `count` cells (width<V>, fewer only in a row narrower than a group) at
    // column k, weighted by `in`: the mask, times the lane weights of a row's last group.
    // Padding lanes have in = 0, and Λ* = 1 keeps 1/Λ* finite there.
    const auto at = [&](int k, V dx, V in, int count) COV_LANES_INLINE_LAMBDA {
      const std::size_t i = first + static_cast<std::size_t>(k);
      const V mi = lanes::loadFirst<V>(q.m + i, count);
      if constexpr (Uniform) {
        return group<true, !FullMask>(s, shape, dx, dy, dy2, invR2, q.scale, in, mi, V{}, V{}, V{});
      } else {
        return group<false, !FullMask>(s, shape, dx, dy, dy2, invR2, q.scale, in, mi,
                                       lanes::loadFirst<V>(phi + i, count),
                                       lanes::loadFirst<V>(target + i, count, 1.0),
                                       lanes::loadFirst<V>(invTarget + i, count, 1.0));
      }
    };
    const auto mask = [&](int k) COV_LANES_INLINE_LAMBDA {
      return FullMask ? lanes::splat<V>(1.0) : lanes::load<V>(inRow + k);
    };
    int k = k0;
    // x − p of the group's cells, advanced by a group's width (a few roundings over a row).
    V dx = dx0 + k * h + step;
    for (; k + W <= k1; k += W, dx += W * h) lanes::store(row + k, at(k, dx, mask(k), W));
    if (k < k1 && k1 >= W) {
      // The last group laid over the row's last W cells: lanes already done (or outside the
      // span) weigh 0 in the sums and keep their value in the patch.
      const int t = k1 - W;
      const V keep = lanes::lastLanes<V>(k1 - k);
      const V sv = at(t, dx0 + t * h + step, mask(t) * keep, W);
      lanes::store(row + t, lanes::select(keep, sv, lanes::load<V>(row + t)));
    } else if (k < k1) {
      const int rest = k1 - k;
      const V in = lanes::loadFirst<V>(inRow + k, rest);
      lanes::storeFirst(row + k, at(k, dx, in, rest), rest);
    }
  }
  out.sigma = lanes::sum(s.a);
  if constexpr (Uniform) {
    const double phi0 = d.uniformPhi();
    const double t0 = d.uniformTarget();
    const double sb = q.scale * lanes::sum(s.b);
    out.err = phi0 * (t0 * out.sigma - sb);
    out.rel = phi0 * (out.sigma - sb / t0);
    out.gx = phi0 * (t0 * lanes::sum(s.gx) - q.scale * lanes::sum(s.gxm));
    out.gy = phi0 * (t0 * lanes::sum(s.gy) - q.scale * lanes::sum(s.gym));
  } else {
    out.err = lanes::sum(s.b);
    out.rel = lanes::sum(s.c);
    out.gx = lanes::sum(s.gx);
    out.gy = lanes::sum(s.gy);
  }
  out.cells = FullMask ? rowCells : static_cast<int>(lanes::sum(s.cells));
}

// The two instantiations of the pass: baseline and, where the CPU has it, AVX2 (Lanes.h).
template <bool Uniform, bool FullMask, class Shape>
void accumulateBaseline(const Pass& q, const Shape& shape, Sums& out) {
  accumulateRows<lanes::V2, Uniform, FullMask>(q, shape, out);
}
#if COV_HAVE_AVX2_PATH
template <bool Uniform, bool FullMask, class Shape>
COV_AVX2_TARGET void accumulateAvx2(const Pass& q, const Shape& shape, Sums& out) {
  accumulateRows<lanes::V4, Uniform, FullMask>(q, shape, out);
}
#endif

template <bool Uniform, bool FullMask, class Shape>
void accumulate(const Pass& q, const Shape& shape, Sums& out) {
#if COV_HAVE_AVX2_PATH
  if (lanes::useAvx2()) return accumulateAvx2<Uniform, FullMask>(q, shape, out);
#endif
  accumulateBaseline<Uniform, FullMask>(q, shape, out);
}

// Uniform fields leave Φ and Λ* out of the cell loop; a domain with every cell inside D_x
// leaves the mask out too (the box is on the grid).
template <class Shape>
void accumulate(const Pass& q, const Shape& shape, Sums& out) {
  const bool full = !q.weight && q.d.insideCount() == q.d.cellCount();
  if (q.d.uniformFields()) {
    if (full) return accumulate<true, true>(q, shape, out);
    return accumulate<true, false>(q, shape, out);
  }
  if (full) return accumulate<false, true>(q, shape, out);
  accumulate<false, false>(q, shape, out);
}
}  // namespace

FootprintIntegrals Footprint::evaluate(const CoverageMap& map, const ActionShape& shape,
                                       double radius, const Vec2& p, CoveragePatch& sigma,
                                       std::vector<double>* sight) {
  if (!(radius > 0.0)) throw std::invalid_argument("Footprint::evaluate(): radius must be > 0");
  const Domain& d = map.domain();
  const auto& g = d.geometry();
  const double h = g.resolution;
  const double r2max = radius * radius;
  const std::uint8_t* mask = d.maskData();
  const double* phi = d.phiData();
  const double* target = d.targetData();

  FootprintIntegrals out;
  Box box{0, 0, -1, -1};
  cellRange(p.y() - radius, p.y() + radius, g.yMin, h, d.sizeY(), box.y0, box.y1);
  cellRange(p.x() - radius, p.x() + radius, g.xMin, h, d.sizeX(), box.x0, box.x1);
  if (box.y1 < box.y0 || box.x1 < box.x0) {
    sigma.resize(0, 0, 0, 0);
    return out;  // the disk does not reach the grid: no action, no error
  }
  sigma.resize(box.x0, box.y0, box.x1 - box.x0 + 1, box.y1 - box.y0 + 1);  // every cell written

  // The line of sight (docs/MODEL.md §10), on a domain with walls: weights over the box.
  const double* weight = nullptr;
  const int bw = box.x1 - box.x0 + 1;
  if (sight && d.hasObstacles()) {
    sight->resize(sigma.increments.size());  // grows once to the footprint's box
    sightWeights(d, p, radius, box.x0, box.y0, bw, box.y1 - box.y0 + 1, sight->data());
    weight = sight->data();
  }
  Sums acc;
  const Pass pass{d, map.storage(), map.scale(), p, radius, box, sigma.increments.data(), weight};
  if (const auto* q = dynamic_cast<const QuadraticShape*>(&shape))
    accumulate(pass, *q, acc);
  else if (const auto* disk = dynamic_cast<const DiskShape*>(&shape))
    accumulate(pass, *disk, acc);
  else
    accumulate(pass, shape, acc);
  out.cells = acc.cells;
  if (!(acc.sigma > 0.0)) return out;

  // Footprint measure dμ = dx/(πR²) (docs/MODEL.md §1): ∫σ dμ = Σσ·h²/(πR²). Renormalising σ
  // to ∫σ dμ = 1 turns every integral into a σ-weighted mean, ∫fσ̃ dμ = Σfσ/Σσ.
  const double mu = h * h / (kPi * r2max);
  out.normaliser = acc.sigma * mu;
  const double B = map.B();
  const double inv = 1.0 / acc.sigma;
  out.weightedError = B * acc.err * inv;  // eq. (6)'s base
  out.varsigma = acc.rel / acc.sigma;     // eq. (12); exactly 1 on an uncovered footprint
  // ∫ BΦ ∂σ̃/∂p (Λ*−Λ) dμ with ∂σ/∂p = g(ρ²)(x − p)/R² (docs/MODEL.md §3)
  out.gradient = Vec2(acc.gx, acc.gy) * (B * inv / r2max);

  // A shape that jumps at the rim (the disk) moves its boundary with p: ∇_p adds
  // σ(1⁻)/(Z·πR²) ∮ BΦ(Λ*−Λ) n ds. Sampled at ~2 points per cell of rim, O(R/h).
  const double rim = shape.rimValue();
  if (rim != 0.0) {
    const int n = std::max(16, static_cast<int>(std::ceil(4.0 * kPi * radius / h)));
    double rx = 0.0, ry = 0.0;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * (k + 0.5) / n;
      const double nx = std::cos(a), ny = std::sin(a);
      const auto c = d.cellAt(p + radius * Vec2(nx, ny));
      if (!c) continue;
      const std::size_t i = d.linearIndex(c->cx, c->cy);
      if (!mask[i]) continue;
      if (weight && !inSight(d, p, c->cx, c->cy)) continue;
      const double f = phi[i] * (target[i] - map.value(i));
      rx += f * nx;
      ry += f * ny;
    }
    const double ds = 2.0 * kPi * radius / n;
    out.gradient += Vec2(rx, ry) * (rim * B * ds / (out.normaliser * kPi * r2max));
  }
  return out;
}

}  // namespace cov
