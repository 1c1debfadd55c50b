#include <cov/core/CoverageMap.h>

#include "util/Lanes.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cov {

namespace {
ScalarGrid makeGrid(const Domain& d) {
  const auto& g = d.geometry();
  const double zero = 0.0;
  ScalarGrid grid;
  grid.setSize(g.xMin, g.xMax, g.yMin, g.yMax, g.resolution, &zero);
  return grid;
}
}  // namespace

CoverageMap::CoverageMap(std::shared_ptr<const Domain> domain, double A, double B)
    : domain_(std::move(domain)), a_(A), b_(B) {
  if (!domain_) throw std::invalid_argument("CoverageMap: null domain");
  if (!(A < 0.0) || !std::isfinite(A)) {
    std::ostringstream os;
    os << "CoverageMap: A=" << A << " must be < 0 (eq. (1) is stable only for A < 0)";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(B)) throw std::invalid_argument("CoverageMap: B is not finite");
  m_ = makeGrid(*domain_);
  cells_ = &*m_.begin();
}

CoverageMap::CoverageMap(const CoverageMap& other)
    : domain_(other.domain_),
      a_(other.a_),
      b_(other.b_),
      time_(other.time_),
      scale_(other.scale_),
      invScale_(other.invScale_),
      m_(other.m_),
      s1_(other.s1_),
      s2_(other.s2_) {
  cells_ = &*m_.begin();
}

CoverageMap& CoverageMap::operator=(const CoverageMap& other) {
  if (this == &other) return *this;
  domain_ = other.domain_;
  a_ = other.a_;
  b_ = other.b_;
  time_ = other.time_;
  scale_ = other.scale_;
  invScale_ = other.invScale_;
  m_ = other.m_;
  cells_ = &*m_.begin();
  s1_ = other.s1_;
  s2_ = other.s2_;
  return *this;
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
  const Domain& d = *domain_;
  s1_ = 0.0;
  s2_ = 0.0;
  const std::size_t n = d.cellCount();
  for (std::size_t i = 0; i < n; ++i) {
    const double m = cells_[i] * scale_;
    cells_[i] = m;
    if (!d.inside(i)) continue;
    s1_ += d.phi(i) * d.target(i) * m;
    s2_ += d.phi(i) * m * m;
  }
  scale_ = 1.0;
  invScale_ = 1.0;
}

namespace {
// One row of a patch into M: dm = src·k·inside, and the changes of the running sums,
// S1 += Σ ΦΛ*·dm and S2 += Σ Φ(2m + dm)·dm. With uniform fields Φ and Λ* leave the loop
// (the caller multiplies them in). In groups of lanes::kLanes cells; the row's last, partial
// group on padded lanes (inside = 0 there: dm = 0).
template <bool Uniform>
void applyRow(const double* src, double k, const double* inside, const double* phi,
              const double* target, double* m, int n, lanes::Lanes& s1, lanes::Lanes& s2) {
  using lanes::kLanes;
  using lanes::Lanes;
  const auto group = [&](const Lanes& dm, const Lanes& mi, const Lanes& phiI,
                         const Lanes& targetI) {
    if constexpr (Uniform) {
      s1 += dm;
      s2 += (2.0 * mi + dm) * dm;
    } else {
      s1 += phiI * targetI * dm;
      s2 += phiI * (2.0 * mi + dm) * dm;
    }
    return mi + dm;
  };
  int c = 0;
  for (; c + kLanes <= n; c += kLanes) {
    const Lanes dm = lanes::load(src + c) * k * lanes::load(inside + c);
    const Lanes mi = lanes::load(m + c);
    if constexpr (Uniform) {
      lanes::store(m + c, group(dm, mi, mi, mi));
    } else {
      lanes::store(m + c, group(dm, mi, lanes::load(phi + c), lanes::load(target + c)));
    }
  }
  if (c < n) {
    const int rest = n - c;
    const Lanes dm = lanes::loadPartial(src + c, rest) * k * lanes::loadPartial(inside + c, rest);
    const Lanes mi = lanes::loadPartial(m + c, rest);
    if constexpr (Uniform) {
      lanes::storePartial(m + c, group(dm, mi, mi, mi), rest);
    } else {
      lanes::storePartial(
          m + c, group(dm, mi, lanes::loadPartial(phi + c, rest), lanes::loadPartial(target + c, rest)),
          rest);
    }
  }
}
}  // namespace

void CoverageMap::applyPatch(const CoveragePatch& patch) {
  if (patch.empty()) return;
  const Domain& d = *domain_;
  const double age = std::exp(a_ * (time_ - patch.stamp));
  // Clip the rectangle to the grid once; the loop then touches only patch cells on the grid.
  const int x0 = std::max(0, patch.cx0);
  const int y0 = std::max(0, patch.cy0);
  const int x1 = std::min(d.sizeX(), patch.cx0 + patch.width);
  const int y1 = std::min(d.sizeY(), patch.cy0 + patch.height);
  if (x1 <= x0 || y1 <= y0) return;
  // Cells outside D_x weigh 0 and zero increments change nothing, so rows need no branch;
  // the running sums of e follow every write (see addAt). O(patch area).
  const double k = age * invScale_;
  const double* phi = d.phiData();
  const double* target = d.targetData();
  const double* inside = d.insideWeightData();
  const bool uniform = d.uniformFields();
  lanes::Lanes s1 = lanes::Lanes::Zero(), s2 = s1;
  for (int cy = y0; cy < y1; ++cy) {
    const double* src = patch.increments.data() +
                        static_cast<std::size_t>(cy - patch.cy0) * static_cast<std::size_t>(patch.width) +
                        static_cast<std::size_t>(x0 - patch.cx0);
    const std::size_t first = d.linearIndex(x0, cy);
    if (uniform) {
      applyRow<true>(src, k, inside + first, phi + first, target + first, cells_ + first, x1 - x0,
                     s1, s2);
    } else {
      applyRow<false>(src, k, inside + first, phi + first, target + first, cells_ + first,
                      x1 - x0, s1, s2);
    }
  }
  const double w = uniform ? d.uniformPhi() : 1.0;
  const double t = uniform ? d.uniformTarget() : 1.0;
  s1_ += w * t * s1.sum();
  s2_ += w * s2.sum();
}

double CoverageMap::squaredError() const {
  const Domain& d = *domain_;
  const double e = d.uncoveredError() +
                   d.cellArea() * scale_ * (scale_ * s2_ - 2.0 * s1_);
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
  for (std::size_t i = 0; i < values.size(); ++i) cells_[i] = d.inside(i) ? values[i] : 0.0;
  renormalise();
}

ScalarGrid CoverageMap::toGrid() const {
  ScalarGrid g = makeGrid(*domain_);
  auto out = g.begin();
  for (std::size_t i = 0; i < domain_->cellCount(); ++i, ++out) *out = value(i);
  return g;
}

}  // namespace cov
