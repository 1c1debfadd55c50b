#include <cov/core/CoverageMap.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "util/Lanes.h"

namespace cov {

CoverageMap::CoverageMap(std::shared_ptr<const Domain> domain, double A, double B)
    : domain_(std::move(domain)), a_(A), b_(B) {
  if (!domain_) throw std::invalid_argument("CoverageMap: null domain");
  if (!(A < 0.0) || !std::isfinite(A)) {
    std::ostringstream os;
    os << "CoverageMap: A=" << A << " must be < 0 (eq. (1) is stable only for A < 0)";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(B)) throw std::invalid_argument("CoverageMap: B is not finite");
  const auto& g = domain_->geometry();
  const double zero = 0.0;
  m_.setSize(g.xMin, g.xMax, g.yMin, g.yMax, g.resolution, &zero);
  tilesX_ = (domain_->sizeX() + kTile - 1) >> kTileShift;
  tilesY_ = (domain_->sizeY() + kTile - 1) >> kTileShift;
  tileWrites_.assign(static_cast<std::size_t>(tilesX_) * static_cast<std::size_t>(tilesY_), 0);
}

std::uint64_t CoverageMap::Generation::next() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

double CoverageMap::depositGain(double dt) const {
  // ∫_0^dt e^{A(dt−τ)} B dτ = (B/−A)(1 − e^{A·dt}); expm1 keeps it exact for small A·dt.
  return (b_ / -a_) * -std::expm1(a_ * dt);
}

void CoverageMap::advance(double dt) {
  if (!(dt >= 0.0)) {
    std::ostringstream os;
    os << "CoverageMap::advance(): dt=" << dt << " must be >= 0";
    throw std::invalid_argument(os.str());
  }
  scale_ *= std::exp(a_ * dt);
  invScale_ = 1.0 / scale_;
  time_ += dt;
  if (scale_ < kRenormaliseBelow) renormalise();
}

void CoverageMap::advanceTo(double t) {
  if (!(t >= time_)) {
    std::ostringstream os;
    os << "CoverageMap::advanceTo(): t=" << t << " is before the map's time " << time_;
    throw std::invalid_argument(os.str());
  }
  scale_ *= std::exp(a_ * (t - time_));
  invScale_ = 1.0 / scale_;
  time_ = t;
  if (scale_ < kRenormaliseBelow) renormalise();
}

void CoverageMap::renormalise() {
  // Folds s into M and recomputes the running sums exactly, which also clears the rounding
  // that the incremental updates of S1 and S2 accumulated. O(cells).
  generation_.id = Generation::next();
  const Domain& d = *domain_;
  s1_ = 0.0;
  s2_ = 0.0;
  double* cells = m_.cells();
  const std::size_t n = d.cellCount();
  for (std::size_t i = 0; i < n; ++i) {
    const double m = cells[i] * scale_;
    cells[i] = m;
    if (!d.inside(i)) continue;
    s1_ += d.phi(i) * d.target(i) * m;
    s2_ += d.phi(i) * m * m;
  }
  scale_ = 1.0;
  invScale_ = 1.0;
}

namespace {
// What one deposit reads and writes: the patch rectangle clipped to the grid.
struct Deposit {
  const Domain& d;
  const CoveragePatch& patch;
  double k;            // increment → ΔM: the patch's age over the map's scale
  int x0, y0, x1, y1;  // [x0, x1) × [y0, y1), on the grid
  double* m;
};

// One group of cells: ΔM = increment·k·inside (cells outside D_x weigh 0, zero increments
// change nothing, so there is no branch), with the changes of the running sums,
// S1 += ΦΛ*·ΔM and S2 += Φ(2M + ΔM)·ΔM. With uniform fields Φ and Λ* leave the loop (the
// caller multiplies them in). Returns the new M.
template <bool Uniform, class V>
COV_LANES_INLINE V depositGroup(V src, V in, V mi, V phiI, V targetI, double k, V& s1, V& s2) {
  const V dm = src * k * in;
  if constexpr (Uniform) {
    s1 += dm;
    s2 += (2.0 * mi + dm) * dm;
  } else {
    s1 += phiI * targetI * dm;
    s2 += phiI * (2.0 * mi + dm) * dm;
  }
  return mi + dm;
}

// The deposit row by row in groups of width<V> cells. O(patch area). Returns S1's and S2's
// changes.
template <class V, bool Uniform>
COV_LANES_INLINE void depositRows(const Deposit& q, double& s1Out, double& s2Out) {
  constexpr int W = lanes::width<V>;
  const double* phi = q.d.phiData();
  const double* target = q.d.targetData();
  const double* inside = q.d.insideWeightData();
  const CoveragePatch& p = q.patch;
  const int n = q.x1 - q.x0;
  V s1{}, s2{};
  for (int cy = q.y0; cy < q.y1; ++cy) {
    const double* srcRow =
        p.increments.data() +
        static_cast<std::size_t>(cy - p.cy0) * static_cast<std::size_t>(p.width) +
        static_cast<std::size_t>(q.x0 - p.cx0);
    const std::size_t first = q.d.linearIndex(q.x0, cy);
    // The group of `count` cells (width<V>, fewer only in a row narrower than a group) at
    // column c, its increments weighted by `weight` (the lanes of a row's last group);
    // padding lanes have inside = 0.
    const auto at = [&](int c, V weight, int count) COV_LANES_INLINE_LAMBDA {
      const std::size_t i = first + static_cast<std::size_t>(c);
      const V mi = lanes::loadFirst<V>(q.m + i, count);
      const V phiI = Uniform ? V{} : lanes::loadFirst<V>(phi + i, count);
      const V targetI = Uniform ? V{} : lanes::loadFirst<V>(target + i, count);
      const V in = lanes::loadFirst<V>(inside + i, count) * weight;
      const V src = lanes::loadFirst<V>(srcRow + c, count);
      lanes::storeFirst(q.m + i, depositGroup<Uniform>(src, in, mi, phiI, targetI, q.k, s1, s2),
                        count);
    };
    int c = 0;
    for (; c + W <= n; c += W) at(c, lanes::splat<V>(1.0), W);
    if (c < n && n >= W) {
      at(n - W, lanes::lastLanes<V>(n - c), W);  // laid over the row's last W cells
    } else if (c < n) {
      at(c, lanes::splat<V>(1.0), n - c);
    }
  }
  s1Out = lanes::sum(s1);
  s2Out = lanes::sum(s2);
}

template <bool Uniform>
void depositBaseline(const Deposit& q, double& s1, double& s2) {
  depositRows<lanes::V2, Uniform>(q, s1, s2);
}
#if COV_HAVE_AVX2_PATH
template <bool Uniform>
COV_AVX2_TARGET void depositAvx2(const Deposit& q, double& s1, double& s2) {
  depositRows<lanes::V4, Uniform>(q, s1, s2);
}
#endif

template <bool Uniform>
void deposit(const Deposit& q, double& s1, double& s2) {
#if COV_HAVE_AVX2_PATH
  if (lanes::useAvx2()) return depositAvx2<Uniform>(q, s1, s2);
#endif
  depositBaseline<Uniform>(q, s1, s2);
}
}  // namespace

void CoverageMap::applyPatch(const CoveragePatch& patch) {
  if (patch.empty()) return;
  const Domain& d = *domain_;
  const double age = std::exp(a_ * (time_ - patch.stamp));
  // Clip the rectangle to the grid once; the loop then touches only patch cells on the grid.
  const Deposit q{d,
                  patch,
                  age * invScale_,
                  std::max(0, patch.cx0),
                  std::max(0, patch.cy0),
                  std::min(d.sizeX(), patch.cx0 + patch.width),
                  std::min(d.sizeY(), patch.cy0 + patch.height),
                  m_.cells()};
  if (q.x1 <= q.x0 || q.y1 <= q.y0) return;
  // The tiles it writes into: at most ⌈(2R/h + 1)/kTile⌉ + 1 a side (9 tiles for R = 10).
  for (int ty = q.y0 >> kTileShift; ty <= (q.y1 - 1) >> kTileShift; ++ty)
    for (int tx = q.x0 >> kTileShift; tx <= (q.x1 - 1) >> kTileShift; ++tx)
      ++tileWrites_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tilesX_) +
                    static_cast<std::size_t>(tx)];
  double s1 = 0.0, s2 = 0.0;
  if (d.uniformFields()) {
    deposit<true>(q, s1, s2);
    s1 *= d.uniformPhi() * d.uniformTarget();
    s2 *= d.uniformPhi();
  } else {
    deposit<false>(q, s1, s2);
  }
  s1_ += s1;
  s2_ += s2;
}

double CoverageMap::squaredError() const {
  const Domain& d = *domain_;
  const double e = d.uncoveredError() + d.cellArea() * scale_ * (scale_ * s2_ - 2.0 * s1_);
  return std::max(0.0, e);  // rounding can leave a tiny negative on a perfect map
}

double CoverageMap::squaredErrorExact() const {
  const Domain& d = *domain_;
  double e = 0.0;
  for (std::size_t i = 0; i < d.cellCount(); ++i) {
    if (!d.inside(i)) continue;
    const double err = d.target(i) - value(i);
    e += d.phi(i) * err * err;
  }
  return e * d.cellArea();
}

double CoverageMap::rmsError() const {
  const double w = domain_->phiIntegral();
  return w > 0.0 ? std::sqrt(squaredError() / w) : 0.0;
}

std::vector<double> CoverageMap::insideValues() const {
  std::vector<double> out;
  out.reserve(domain_->insideCount());
  for (std::size_t i = 0; i < domain_->cellCount(); ++i)
    if (domain_->inside(i)) out.push_back(value(i));
  return out;
}

void CoverageMap::copyValues(std::vector<double>& out) const {
  const std::size_t n = domain_->cellCount();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = value(i);
}

void CoverageMap::setValues(const std::vector<double>& values, double time) {
  const Domain& d = *domain_;
  if (values.size() != d.cellCount()) {
    std::ostringstream os;
    os << "CoverageMap::setValues(): " << values.size() << " values for " << d.cellCount()
       << " cells";
    throw std::invalid_argument(os.str());
  }
  scale_ = 1.0;
  invScale_ = 1.0;
  time_ = time;
  double* cells = m_.cells();
  for (std::size_t i = 0; i < values.size(); ++i) cells[i] = d.inside(i) ? values[i] : 0.0;
  renormalise();
}

}  // namespace cov
