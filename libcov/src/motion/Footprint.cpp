#include <cov/motion/Footprint.h>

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

struct Sums {
  double sigma{0.0}, err{0.0}, rel{0.0}, gx{0.0}, gy{0.0};
  int cells{0};
};

// The pass over the disk, templated on the shape so that a final shape class's σ and g
// inline into the loop (one virtual call per cell cost more than the cell's arithmetic).
template <class Shape>
void accumulate(const CoverageMap& map, const Shape& shape, double radius, const Vec2& p,
                int y0, int y1, CoveragePatch& sigma, Sums& acc) {
  const Domain& d = map.domain();
  const auto& g = d.geometry();
  const double h = g.resolution;
  const double r2max = radius * radius;
  const double invR2 = 1.0 / r2max;
  const double* phi = d.phiData();
  const double* invTarget = d.inverseTargetData();
  const double* target = d.targetData();
  const double* inside = d.insideWeightData();
  const double* m = map.storage();
  const double scale = map.scale();
  // One pass over the disk's rows (≈ πR²/h² cells): the raw sums of σ, Φσ(Λ*−Λ),
  // Φσ(Λ*−Λ)/Λ* and Φ(Λ*−Λ)·g(ρ²)·(x − p), and σ itself into the patch. The row loop has no
  // branch (cells outside D_x weigh 0), so it vectorises; ~25 flops a cell.
  double sumSigma = 0.0, sumErr = 0.0, sumRel = 0.0, gx = 0.0, gy = 0.0, cells = 0.0;
  for (int cy = y0; cy <= y1; ++cy) {
    const double dy = g.yMin + (cy + 0.5) * h - p.y();
    const double half2 = r2max - dy * dy;
    if (half2 < 0.0) continue;
    const double half = std::sqrt(half2);
    int cxa = 0, cxb = -1;
    cellRange(p.x() - half, p.x() + half, g.xMin, h, d.sizeX(), cxa, cxb);
    double* out = &sigma.at(0, cy - y0) - sigma.cx0 + cxa;  // out[k] is cell cxa + k
    const std::size_t first = d.linearIndex(cxa, cy);
    const double dx0 = g.xMin + (cxa + 0.5) * h - p.x();
    const double dy2 = dy * dy;
    const int n = cxb - cxa + 1;
#pragma omp simd reduction(+ : sumSigma, sumErr, sumRel, gx, gy, cells)
    for (int k = 0; k < n; ++k) {
      const std::size_t i = first + static_cast<std::size_t>(k);
      const double dx = dx0 + k * h;
      // ρ² ≤ 1 by the choice of the row's span, up to one rounding (no clamp: no branch).
      const double rho2 = (dx * dx + dy2) * invR2;
      const double in = inside[i];
      const double sv = shape.value(rho2) * in;
      const double w = phi[i] * (target[i] - scale * m[i]);
      sumSigma += sv;
      sumErr += w * sv;
      sumRel += w * sv * invTarget[i];
      const double gf = w * shape.gradientFactor(rho2) * in;
      gx += gf * dx;
      gy += gf * dy;
      out[k] = sv;
      cells += in;
    }
  }
  acc.sigma = sumSigma;
  acc.err = sumErr;
  acc.rel = sumRel;
  acc.gx = gx;
  acc.gy = gy;
  acc.cells = static_cast<int>(cells);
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
  int y0 = 0, y1 = -1, x0 = 0, x1 = -1;
  cellRange(p.y() - radius, p.y() + radius, g.yMin, h, d.sizeY(), y0, y1);
  cellRange(p.x() - radius, p.x() + radius, g.xMin, h, d.sizeX(), x0, x1);
  if (y1 < y0 || x1 < x0) {
    sigma.reset(0, 0, 0, 0);
    return out;  // the disk does not reach the grid: no action, no error
  }
  sigma.reset(x0, y0, x1 - x0 + 1, y1 - y0 + 1);

  Sums acc;
  if (const auto* q = dynamic_cast<const QuadraticShape*>(&shape))
    accumulate(map, *q, radius, p, y0, y1, sigma, acc);
  else if (const auto* disk = dynamic_cast<const DiskShape*>(&shape))
    accumulate(map, *disk, radius, p, y0, y1, sigma, acc);
  else
    accumulate(map, shape, radius, p, y0, y1, sigma, acc);
  out.cells = acc.cells;
  if (!(acc.sigma > 0.0)) return out;

  // Footprint measure dμ = dx/(πR²) (MODEL-NOTES §1): ∫σ dμ = Σσ·h²/(πR²). Renormalising σ
  // to ∫σ dμ = 1 turns every integral into a σ-weighted mean, ∫fσ̃ dμ = Σfσ/Σσ.
  const double mu = h * h / (kPi * r2max);
  out.normaliser = acc.sigma * mu;
  const double B = map.B();
  const double inv = 1.0 / acc.sigma;
  out.weightedError = B * acc.err * inv;  // eq. (6)'s base
  out.varsigma = acc.rel * inv;           // eq. (12)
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
