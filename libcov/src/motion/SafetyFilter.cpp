#include <cov/motion/SafetyFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cov {
namespace {

// The filter keeps pairs this much (relative to d_min) beyond d_min, so that the rounding of
// the positions' sums and of the distance's square root never lands a pair below d_min.
constexpr double kRoundingMargin = 1e-9;
// A candidate satisfies a plane to this much of rounding (units of velocity).
double planeTolerance(double b) { return 1e-12 * (1.0 + std::abs(b)); }

}  // namespace

bool PlaneSet::holds(const Vec2& u) const {
  for (std::size_t k = 0; k < count; ++k)
    if (planes[k].a.dot(u) < planes[k].b - planeTolerance(planes[k].b)) return false;
  return true;
}

std::optional<Vec2> nearestFeasible(const Vec2& u0, const HalfPlane* planes, std::size_t n,
                                    double radius) {
  const bool disk = std::isfinite(radius);
  const double r2 = radius * radius;
  const auto feasible = [&](const Vec2& c) {
    for (std::size_t k = 0; k < n; ++k)
      if (planes[k].a.dot(c) < planes[k].b - planeTolerance(planes[k].b)) return false;
    return !disk || c.squaredNorm() <= r2 * (1.0 + 1e-12);
  };
  if (feasible(u0)) return u0;
  // The minimiser of |u − u0|² over a convex set with u0 outside lies on its boundary, where
  // one or two constraints are active (KKT): the projection onto one line, the radial
  // projection onto the circle, or a point where two boundaries meet. Every candidate is
  // tried; the nearest feasible one is the minimiser.
  std::optional<Vec2> best;
  double bestD = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& c) {
    const double d = (c - u0).squaredNorm();
    if (d < bestD && feasible(c)) {
      bestD = d;
      best = c;
    }
  };
  for (std::size_t k = 0; k < n; ++k)
    consider(u0 + (planes[k].b - planes[k].a.dot(u0)) * planes[k].a);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t l = k + 1; l < n; ++l) {
      const Vec2& a = planes[k].a;
      const Vec2& c = planes[l].a;
      const double det = a.x() * c.y() - a.y() * c.x();
      if (std::abs(det) < 1e-12) continue;  // parallel: no vertex (the projections cover it)
      consider(Vec2((planes[k].b * c.y() - planes[l].b * a.y()) / det,
                    (a.x() * planes[l].b - c.x() * planes[k].b) / det));
    }
  if (disk) {
    const double norm = u0.norm();
    if (norm > radius) consider(u0 * (radius / norm));
    for (std::size_t k = 0; k < n; ++k) {
      const double b = planes[k].b;
      if (b * b > r2) continue;  // the line misses the disk
      const Vec2 foot = b * planes[k].a;
      const Vec2 along(-planes[k].a.y(), planes[k].a.x());
      const double h = std::sqrt(r2 - b * b);
      consider(foot + h * along);
      consider(foot - h * along);
    }
  }
  return best;
}

namespace {
// Below this many points every pair is tried; above, a sweep along x.
constexpr std::size_t kSweepFrom = 32;

// The smallest squared distance, by a sweep along x over the points sorted by x: a pair whose
// x-gap alone is at least the best so far is never nearer, so each point meets only the
// points of a strip of the best's width ahead of it: O(N log N + N·strip) against O(N²) for
// every pair. Exact: the same squared distances are compared as with every pair (a skipped
// pair's dx² + dy² ≥ dx² ≥ the best, in floating point too), so the same minimum comes out.
// The sorted copy lives in a buffer of the calling thread that only grows.
template <class P, class PointOf>
double closest(const std::vector<P>& items, PointOf pointOf) {
  double d2 = std::numeric_limits<double>::infinity();
  const bool nan = std::any_of(items.begin(), items.end(),
                               [&](const P& item) { return std::isnan(pointOf(item).x()); });
  if (items.size() < kSweepFrom || nan) {  // (NaN has no place in a sort)
    for (std::size_t i = 0; i < items.size(); ++i)
      for (std::size_t j = i + 1; j < items.size(); ++j)
        d2 = std::min(d2, (pointOf(items[i]) - pointOf(items[j])).squaredNorm());
    return std::sqrt(d2);
  }
  thread_local std::vector<Vec2> sorted;
  sorted.clear();
  for (const P& item : items) sorted.push_back(pointOf(item));
  std::sort(sorted.begin(), sorted.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  for (std::size_t i = 0; i < sorted.size(); ++i)
    for (std::size_t j = i + 1; j < sorted.size(); ++j) {
      const Vec2 gap = sorted[j] - sorted[i];
      if (gap.x() * gap.x() >= d2) break;
      d2 = std::min(d2, gap.squaredNorm());
    }
  return std::sqrt(d2);
}
}  // namespace

double closestPair(const std::vector<Vec2>& points) {
  return closest(points, [](const Vec2& p) -> const Vec2& { return p; });
}

double closestPair(const std::vector<Pose>& poses) {
  return closest(poses, [](const Pose& p) -> const Vec2& { return p.p; });
}

SafetyFilter::SafetyFilter(const SafetyParams& params, std::size_t teamSize) : params_(params) {
  if (!params_.enabled()) throw std::invalid_argument("SafetyFilter: min_separation must be > 0");
  planes_.reserve(teamSize + 4);
}

const SafetyResult& SafetyFilter::filter(std::size_t self, const std::vector<SafetyBody>& team,
                                         const Vec2& nominal, double dt, const ControlSet& set) {
  const std::optional<Vec2> own = nearestFeasible(
      nominal, set.sides.data(), static_cast<std::size_t>(set.sideCount), set.maxSpeed);
  return filter(self, team, nominal, own ? *own : Vec2(0.0, 0.0), dt,
                set);  // (a set is never empty)
}

const SafetyResult& SafetyFilter::filter(std::size_t self, const std::vector<SafetyBody>& team,
                                         const Vec2& nominal, const Vec2& realised, double dt,
                                         const ControlSet& set) {
  const SafetyBody& me = team[self];
  const double margin = kRoundingMargin * params_.minSeparation;
  planes_.clear();
  // One plane per neighbour that can bind (docs/MODEL.md §9): with n the unit vector from
  // j to self and ρ their distance, |r + w| ≥ n·(r + w) gives ρ' ≥ ρ + n·(Δz_self − Δz_j),
  // so n·u·dt ≥ −share·(ρ − reach_j − d) + stepError keeps ρ' ≥ d.
  for (std::size_t j = 0; j < team.size(); ++j) {
    if (j == self) continue;
    const SafetyBody& o = team[j];
    const Vec2 r = me.point - o.point;
    const double rho = r.norm();
    const bool fresh = !(o.age > 0.0);
    const double reach = fresh ? 0.0 : o.maxSpeed * (o.age + dt);
    const double gap = rho - reach - (params_.minSeparation + me.offset + o.offset + margin);
    const double share = fresh ? 0.5 : 1.0;
    const double b = (-share * gap + set.stepError) / dt;
    if (b <= -me.maxSpeed) continue;  // holds for every |u| ≤ the robot's speed
    const Vec2 n = rho > 0.0 ? Vec2(r / rho) : Vec2(self < j ? 1.0 : -1.0, 0.0);
    planes_.push_back({n, b});
  }
  SafetyResult& res = result_;
  res.constraints = static_cast<int>(planes_.size());
  res.stopped = false;
  const std::size_t neighbours = planes_.size();
  // What the base makes of the nominal command; when no neighbour's plane cuts it off the
  // filter changes nothing.
  bool cut = false;
  for (std::size_t k = 0; k < neighbours && !cut; ++k)
    cut = planes_[k].a.dot(realised) < planes_[k].b - planeTolerance(planes_[k].b);
  if (!cut) {
    res.u = nominal;
    res.active = false;
    return res;
  }
  for (int k = 0; k < set.sideCount; ++k) planes_.push_back(set.sides[static_cast<std::size_t>(k)]);
  const std::optional<Vec2> safe =
      nearestFeasible(nominal, planes_.data(), planes_.size(), set.maxSpeed);
  // Boxed in: no velocity of the set keeps every margin. Stopping keeps the pair's own share
  // (Δz = 0 for both kinematics, docs/MODEL.md §9).
  res.u = safe ? *safe : Vec2(0.0, 0.0);
  res.stopped = !safe;
  res.active = true;
  return res;
}

}  // namespace cov
