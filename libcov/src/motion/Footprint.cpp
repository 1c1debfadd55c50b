#include <cov/motion/Footprint.h>

#include "util/Lanes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cov {

namespace {
constexpr double kPi = 3.14159265358979323846;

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

// The bounding box of the disk, clipped to the grid.
struct Box {
  int x0, y0, x1, y1;  // inclusive
};

using lanes::kLanes;
using lanes::Lanes;

// 1 where ρ² ≤ 1, 0 beyond the rim, by arithmetic: Eigen 3.4 evaluates select() lane by lane
// with a branch. Beyond the rim ρ² − 1 ≥ 2⁻⁵² (the spacing of doubles at 1), so
// (1 − ρ²)·1e300 + 1 < −1e280 and clamps to 0; within it the value is ≥ 1 and clamps to 1.
EIGEN_ALWAYS_INLINE Lanes withinRim(const Lanes& rho2) {
  return ((1.0 - rho2) * 1e300 + 1.0).max(0.0).min(1.0);
}

// σ(ρ²) and g(ρ²) on a group of cells; 0 beyond the rim (ActionShape's contract).
EIGEN_ALWAYS_INLINE Lanes sigmaOf(const QuadraticShape&, const Lanes& rho2) {
  return QuadraticShape::sigmaOf(Lanes((1.0 - rho2).max(0.0)));
}
EIGEN_ALWAYS_INLINE Lanes gradientOf(const QuadraticShape&, const Lanes& rho2) {
  return QuadraticShape::gradientFactorOf(Lanes((1.0 - rho2).max(0.0)));
}
EIGEN_ALWAYS_INLINE Lanes sigmaOf(const DiskShape&, const Lanes& rho2) {
  return withinRim(rho2);
}
EIGEN_ALWAYS_INLINE Lanes gradientOf(const DiskShape&, const Lanes&) { return Lanes::Zero(); }
// Any other shape, through its virtual functions (a call per cell).
EIGEN_ALWAYS_INLINE Lanes sigmaOf(const ActionShape& s, const Lanes& rho2) {
  return rho2.unaryExpr([&s](double r) { return s.value(r); });
}
EIGEN_ALWAYS_INLINE Lanes gradientOf(const ActionShape& s, const Lanes& rho2) {
  return rho2.unaryExpr([&s](double r) { return s.gradientFactor(r); });
}

// The pass over the disk's bounding box, templated on the shape so that a final shape
// class's σ and g inline into the loop, and on whether the fields are uniform. Every cell of
// the box is visited and written (σ = g = 0 beyond the rim): ~(2R/h)² cells, 4/π of the disk,
// in rows of one fixed length with no per-row set-up, and the patch needs no clearing pass.
// Cost: ~(2R/h)²/2 groups of two cells, ~25 vector operations a group (uniform fields; ~30
// with Φ and Λ* read per cell). A row's last, partial group runs on zero-padded lanes: a cell
// with `inside` = 0 adds nothing to any sum.
template <bool Uniform, class Shape>
void accumulate(const CoverageMap& map, const Shape& shape, double radius, const Vec2& p,
                const Box& box, double* out, Sums& acc) {
  const Domain& d = map.domain();
  const auto& g = d.geometry();
  const double h = g.resolution;
  const double invR2 = 1.0 / (radius * radius);
  const double* phi = d.phiData();
  const double* invTarget = d.inverseTargetData();
  const double* target = d.targetData();
  const double* inside = d.insideWeightData();
  const double* m = map.storage();
  const double scale = map.scale();
  const int n = box.x1 - box.x0 + 1;
  const Lanes step = Lanes::LinSpaced(0.0, (kLanes - 1) * h);
  const double dx0 = g.xMin + (box.x0 + 0.5) * h - p.x();
  // Uniform: a = Σσ, b = Σσm, gx = Σ g(x−p), gxm = Σ g·m(x−p), and the same in y.
  // Otherwise: a = Σσ, b = Σ wσ, c = Σ wσ/Λ*, gx = Σ w·g(x−p), gy = Σ w·g(y−p).
  Lanes a = Lanes::Zero(), b = a, c = a, gx = a, gy = a, gxm = a, gym = a, cells = a;
  const auto group = [&](double dx, double dy, double dy2, const Lanes& in,
                         const Lanes& mi, const Lanes& phiI, const Lanes& targetI,
                         const Lanes& invTargetI) {
    const Lanes dxs = dx + step;
    const Lanes rho2 = dxs.square() * invR2 + dy2;
    const Lanes sv = sigmaOf(shape, rho2) * in;
    const Lanes gf = gradientOf(shape, rho2) * in;
    a += sv;
    if constexpr (Uniform) {
      // Λ = 0 outside D_x (M is never written there), so σm needs no mask.
      b += sv * mi;
      gx += gf * dxs;
      gy += gf * dy;
      gxm += gf * mi * dxs;
      gym += gf * mi * dy;
    } else {
      const Lanes w = phiI * (targetI - scale * mi);
      b += w * sv;
      c += w * sv * invTargetI;
      gx += w * gf * dxs;
      gy += w * gf * dy;
    }
    cells += withinRim(rho2) * in;
    return sv;
  };
  const Lanes none = Lanes::Zero();
  for (int cy = box.y0; cy <= box.y1; ++cy, out += n) {
    const double dy = g.yMin + (cy + 0.5) * h - p.y();
    const double dy2 = dy * dy * invR2;
    const std::size_t first = d.linearIndex(box.x0, cy);
    int k = 0;
    for (; k + kLanes <= n; k += kLanes) {
      const std::size_t i = first + static_cast<std::size_t>(k);
      const Lanes in = lanes::load(inside + i);
      const Lanes mi = lanes::load(m + i);
      Lanes sv;
      if constexpr (Uniform) {
        sv = group(dx0 + k * h, dy, dy2, in, mi, none, none, none);
      } else {
        sv = group(dx0 + k * h, dy, dy2, in, mi, lanes::load(phi + i), lanes::load(target + i),
                   lanes::load(invTarget + i));
      }
      lanes::store(out + k, sv);
    }
    if (k < n) {
      const int rest = n - k;
      const std::size_t i = first + static_cast<std::size_t>(k);
      const Lanes in = lanes::loadPartial(inside + i, rest);
      const Lanes mi = lanes::loadPartial(m + i, rest);
      Lanes sv;
      if constexpr (Uniform) {
        sv = group(dx0 + k * h, dy, dy2, in, mi, none, none, none);
      } else {
        // Λ* = 1 in the padding keeps 1/Λ* finite; `inside` = 0 there zeroes every term.
        sv = group(dx0 + k * h, dy, dy2, in, mi, lanes::loadPartial(phi + i, rest),
                   lanes::loadPartial(target + i, rest, 1.0),
                   lanes::loadPartial(invTarget + i, rest, 1.0));
      }
      lanes::storePartial(out + k, sv, rest);
    }
  }
  acc.sigma = a.sum();
  if constexpr (Uniform) {
    const double phi0 = d.uniformPhi();
    const double t0 = d.uniformTarget();
    const double sb = scale * b.sum();
    acc.err = phi0 * (t0 * acc.sigma - sb);
    acc.rel = phi0 * (acc.sigma - sb / t0);
    acc.gx = phi0 * (t0 * gx.sum() - scale * gxm.sum());
    acc.gy = phi0 * (t0 * gy.sum() - scale * gym.sum());
  } else {
    acc.err = b.sum();
    acc.rel = c.sum();
    acc.gx = gx.sum();
    acc.gy = gy.sum();
  }
  acc.cells = static_cast<int>(cells.sum());
}

template <class Shape>
void accumulate(const CoverageMap& map, const Shape& shape, double radius, const Vec2& p,
                const Box& box, double* out, Sums& acc) {
  if (map.domain().uniformFields())
    accumulate<true>(map, shape, radius, p, box, out, acc);
  else
    accumulate<false>(map, shape, radius, p, box, out, acc);
}
}  // namespace

FootprintIntegrals Footprint::evaluate(const CoverageMap& map, const ActionShape& shape,
                                       double radius, const Vec2& p, CoveragePatch& sigma) {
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

  Sums acc;
  double* cells = sigma.increments.data();
  if (const auto* q = dynamic_cast<const QuadraticShape*>(&shape))
    accumulate(map, *q, radius, p, box, cells, acc);
  else if (const auto* disk = dynamic_cast<const DiskShape*>(&shape))
    accumulate(map, *disk, radius, p, box, cells, acc);
  else
    accumulate(map, shape, radius, p, box, cells, acc);
  out.cells = acc.cells;
  if (!(acc.sigma > 0.0)) return out;

  // Footprint measure dμ = dx/(πR²) (MODEL-NOTES §1): ∫σ dμ = Σσ·h²/(πR²). Renormalising σ
  // to ∫σ dμ = 1 turns every integral into a σ-weighted mean, ∫fσ̃ dμ = Σfσ/Σσ.
  const double mu = h * h / (kPi * r2max);
  out.normaliser = acc.sigma * mu;
  const double B = map.B();
  const double inv = 1.0 / acc.sigma;
  out.weightedError = B * acc.err * inv;  // eq. (6)'s base
  out.varsigma = acc.rel / acc.sigma;     // eq. (12); exactly 1 on an uncovered footprint
  // ∫ BΦ ∂σ̃/∂p (Λ*−Λ) dμ with ∂σ/∂p = g(ρ²)(x − p)/R² (MODEL-NOTES §3)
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
