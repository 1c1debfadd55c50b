#include <cov/motion/WallGuard.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cov {

namespace {

struct Box {
  double x0, y0, x1, y1;
};

Box cellBox(const Domain& d, int cx, int cy) {
  const Domain::Geometry& g = d.geometry();
  const double h = g.resolution;
  return {g.xMin + cx * h, g.yMin + cy * h, g.xMin + (cx + 1) * h, g.yMin + (cy + 1) * h};
}

double pointBoxDistance(const Vec2& p, const Box& b) {
  const double dx = std::max({b.x0 - p.x(), 0.0, p.x() - b.x1});
  const double dy = std::max({b.y0 - p.y(), 0.0, p.y() - b.y1});
  return std::hypot(dx, dy);
}

double pointSegmentDistance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0.0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + s * ab - q).norm();
}

// Whether [a, b] meets the closed box (Liang–Barsky: clip the segment's parameter range by
// each slab).
bool segmentMeetsBox(const Vec2& a, const Vec2& b, const Box& box) {
  double lo = 0.0;
  double hi = 1.0;
  const double d[2] = {b.x() - a.x(), b.y() - a.y()};
  const double o[2] = {a.x(), a.y()};
  const double mn[2] = {box.x0, box.y0};
  const double mx[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < mn[k] || o[k] > mx[k]) return false;
      continue;
    }
    double t0 = (mn[k] - o[k]) / d[k];
    double t1 = (mx[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// Segment to box: 0 when they meet, else attained at an end of the segment or a corner of
// the box (two disjoint convex sets in the plane).
double segmentBoxDistance(const Vec2& a, const Vec2& b, const Box& box) {
  if (segmentMeetsBox(a, b, box)) return 0.0;
  double best = std::min(pointBoxDistance(a, box), pointBoxDistance(b, box));
  for (const Vec2& c :
       {Vec2(box.x0, box.y0), Vec2(box.x1, box.y0), Vec2(box.x0, box.y1), Vec2(box.x1, box.y1)})
    best = std::min(best, pointSegmentDistance(c, a, b));
  return best;
}

// The cells whose squares may lie within `reach` of [a, b], clamped to the grid; false when
// none is on the grid (or the segment is not finite).
bool cellRange(const Domain& d, const Vec2& a, const Vec2& b, double reach, int& x0, int& y0,
               int& x1, int& y1) {
  const Domain::Geometry& g = d.geometry();
  const double h = g.resolution;
  const double fx0 = std::floor((std::min(a.x(), b.x()) - reach - g.xMin) / h);
  const double fy0 = std::floor((std::min(a.y(), b.y()) - reach - g.yMin) / h);
  const double fx1 = std::floor((std::max(a.x(), b.x()) + reach - g.xMin) / h);
  const double fy1 = std::floor((std::max(a.y(), b.y()) + reach - g.yMin) / h);
  if (!(std::isfinite(fx0) && std::isfinite(fy0) && std::isfinite(fx1) && std::isfinite(fy1)))
    return false;
  if (fx1 < 0.0 || fy1 < 0.0 || fx0 >= d.sizeX() || fy0 >= d.sizeY()) return false;
  x0 = static_cast<int>(std::max(fx0, 0.0));
  y0 = static_cast<int>(std::max(fy0, 0.0));
  x1 = static_cast<int>(std::min(fx1, d.sizeX() - 1.0));
  y1 = static_cast<int>(std::min(fy1, d.sizeY() - 1.0));
  return true;
}

// The nearest point of the occupied squares within `reach` of p, or p itself when none.
Vec2 nearestWallPoint(const Domain& d, const Vec2& p, double reach) {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  Vec2 best = p;
  double bestDistance = std::numeric_limits<double>::infinity();
  if (!cellRange(d, p, p, reach, x0, y0, x1, y1)) return best;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      if (!d.occupied(d.linearIndex(cx, cy))) continue;
      const Box b = cellBox(d, cx, cy);
      const Vec2 q(std::clamp(p.x(), b.x0, b.x1), std::clamp(p.y(), b.y0, b.y1));
      const double dist = (q - p).norm();
      if (dist < bestDistance) {
        bestDistance = dist;
        best = q;
      }
    }
  return best;
}

}  // namespace

double obstacleDistance(const Domain& d, const Vec2& a, const Vec2& b, double reach) {
  double best = std::numeric_limits<double>::infinity();
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  if (!d.hasObstacles() || !cellRange(d, a, b, reach, x0, y0, x1, y1)) return best;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
      if (d.occupied(d.linearIndex(cx, cy)))
        best = std::min(best, segmentBoxDistance(a, b, cellBox(d, cx, cy)));
  return best;
}

bool overlapsObstacle(const Domain& d, const Vec2& p, double bodyRadius) {
  if (!d.hasObstacles()) return false;
  if (const auto c = d.cellAt(p); c && d.occupied(c->cx, c->cy)) return true;
  return obstacleDistance(d, p, p, bodyRadius) < bodyRadius;
}

std::vector<std::uint8_t> drivableCells(const Domain& d, double bodyRadius) {
  const double need = wallClearance(d, bodyRadius);
  std::vector<std::uint8_t> out(d.cellCount(), 0);
  for (int cy = 0; cy < d.sizeY(); ++cy)
    for (int cx = 0; cx < d.sizeX(); ++cx) {
      const std::size_t i = d.linearIndex(cx, cy);
      const Vec2 c = d.cellCentre(cx, cy);
      out[i] = !d.occupied(i) && !(obstacleDistance(d, c, c, need) < need);
    }
  return out;
}

double wallClearance(const Domain& d, double bodyRadius) {
  return bodyRadius + 1e-6 * d.resolution();
}

Vec2 guardWalls(const Domain& d, double bodyRadius, const Vec2& p, const Vec2& u, double dt,
                const PlaneSet& pairs) {
  if (!d.hasObstacles()) return u;
  const double need = wallClearance(d, bodyRadius);
  const auto clear = [&](const Vec2& v) {
    return !(obstacleDistance(d, p, p + v * dt, need) < need);
  };
  if (clear(u)) return u;
  // Slide: drop the component of u into the wall nearest to where u leads.
  const double reach = need + u.norm() * dt + d.resolution();
  const Vec2 wall = nearestWallPoint(d, p, reach);
  Vec2 v = u;
  const Vec2 away = p - wall;
  if (const double n = away.norm(); n > 0.0) {
    const Vec2 normal = away / n;
    const double into = v.dot(normal);
    if (into < 0.0) v -= into * normal;
    if (pairs.holds(v)) {
      if (clear(v)) return v;
    } else {
      v = u;  // a slide out of a neighbour's plane: shorten u instead (docs/MODEL.md §9)
    }
  }
  // The longest clear part of v: clear(0) holds, and the swept body only grows with s.
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (clear(v * mid))
      lo = mid;
    else
      hi = mid;
  }
  return v * lo;
}

double controlledPointRadius(double bodyRadius, const Kinematics& k, double dt) {
  return bodyRadius + (k.unicycle() ? k.params().offset + k.stepDeviation(dt) : 0.0);
}

double startRadius(double bodyRadius, const Kinematics& k, double dt) {
  return controlledPointRadius(bodyRadius, k, dt) + (k.unicycle() ? k.params().offset : 0.0);
}

Vec2 guardWalls(const Domain& d, double bodyRadius, const Pose& pose, const Vec2& u, double dt,
                const Kinematics& k, const PlaneSet& pairs) {
  if (!d.hasObstacles()) return u;
  // The disc of radius r + ℓ around z holds the body at p = z − ℓ·(cos θ, sin θ) whatever θ:
  // kept clear, the body is. z's arc over the step must keep that disc clear (`safe`); where
  // it ends, z keeps a buffer b (stepDeviation) more (`keep`), so that the next arc, whose
  // margin over its chord is at most b, is never refused at its very start (docs/MODEL.md §10).
  const double keep = wallClearance(d, controlledPointRadius(bodyRadius, k, dt));
  const double safe = keep - k.stepDeviation(dt);
  const Vec2 z = k.controlledPoint(pose);
  // Within the buffer already (a start at its edge): z may stay, not come closer.
  const double keepHere = std::min(keep, obstacleDistance(d, z, z, keep));
  const auto clear = [&](const Vec2& v) {
    // (v, ω) held over dt turn the whole robot about one centre: z runs along a circular arc
    // at its speed |ż|, which lies within the arc's sagitta (radius |ż/ω|, for a turn up to π)
    // and never more than half its length from the chord z → z'.
    const BaseCommand c = k.command(v, pose.theta);
    const Vec2 next = k.controlledPoint(k.step(pose, v, c, dt));
    const double arc = k.velocityAt(c, pose.theta).norm() * dt;
    const double turn = std::abs(c.omega) * dt;
    double bulge = 0.5 * arc;
    if (turn <= 3.141592653589793)  // ρ(1 − cos(φ/2)) with ρ = arc/φ; arc·φ/8 as φ → 0
      bulge = std::min(bulge,
                       turn > 1e-4 ? arc / turn * (1.0 - std::cos(0.5 * turn)) : arc * turn / 8.0);
    const double margin = safe + bulge;
    return !(obstacleDistance(d, z, next, margin) < margin) &&
           !(obstacleDistance(d, next, next, keepHere) < keepHere);
  };
  if (clear(u)) return u;
  // Slide: drop u's component into the wall nearest z. z starts along v, but its arc turns
  // with the robot (by ωdt over the step) and may bend back toward the wall it slides along:
  // then v is tilted away from the wall by the least that clears it (v + λ|v|·n, λ ≤ 1).
  const double reach = keep + u.norm() * dt + d.resolution();
  const Vec2 wall = nearestWallPoint(d, z, reach);
  Vec2 v = u;
  const Vec2 away = z - wall;
  if (const double n = away.norm(); n > 0.0) {
    const Vec2 normal = away / n;
    const double into = v.dot(normal);
    if (into < 0.0) v -= into * normal;
    if (!pairs.holds(v)) {
      v = u;  // a slide out of a neighbour's plane: shorten u instead (docs/MODEL.md §9)
    } else if (clear(v)) {
      return v;
    } else if (const Vec2 tilt = v.norm() * normal; clear(v + tilt)) {
      double lo = 0.0;  // blocked
      double hi = 1.0;  // clear
      for (int halving = 0; halving < 20; ++halving) {
        const double mid = 0.5 * (lo + hi);
        if (clear(v + mid * tilt))
          hi = mid;
        else
          lo = mid;
      }
      if (pairs.holds(v + hi * tilt)) return v + hi * tilt;
    }
  }
  // The longest clear part of v: v = 0 stops the robot (z stays, and it is clear).
  double lo = 0.0;
  double hi = 1.0;
  for (int halving = 0; halving < 40; ++halving) {
    const double mid = 0.5 * (lo + hi);
    if (clear(v * mid))
      lo = mid;
    else
      hi = mid;
  }
  return v * lo;
}

}  // namespace cov
