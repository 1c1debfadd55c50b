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

Vec2 guardWalls(const Domain& d, double bodyRadius, const Vec2& p, const Vec2& u, double dt) {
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
    if (clear(v)) return v;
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

Vec2 guardWalls(const Domain& d, double bodyRadius, const Pose& pose, const Vec2& u, double dt,
                const Kinematics& k) {
  if (!d.hasObstacles()) return u;
  const double need = wallClearance(d, bodyRadius);
  const auto clear = [&](const Vec2& v) {
    const BaseCommand c = k.command(v, pose.theta);
    const Pose next = k.step(pose, v, c, dt);
    const double arc = std::abs(c.v) * dt;
    const double turn = std::abs(c.omega) * dt;
    // The arc's farthest point from its chord: the sagitta (radius |v/ω|) for a turn up to
    // π, and never more than half the arc from the chord's nearer end.
    double bulge = 0.5 * arc;
    if (turn > 0.0 && turn <= 3.141592653589793)
      bulge = std::min(bulge, arc / turn * (1.0 - std::cos(0.5 * turn)));
    const double margin = need + bulge;
    return !(obstacleDistance(d, pose.p, next.p, margin) < margin);
  };
  if (clear(u)) return u;
  const Vec2 heading(std::cos(pose.theta), std::sin(pose.theta));
  const Vec2 side(-heading.y(), heading.x());
  const double reach = need + k.params().offset + u.norm() * dt + d.resolution();
  const Vec2 wall = nearestWallPoint(d, pose.p, reach);
  Vec2 v = u;
  const Vec2 away = pose.p - wall;
  if (const double n = away.norm(); n > 0.0) {
    const Vec2 normal = away / n;
    const double into = v.dot(normal);
    if (into < 0.0) v -= into * normal;
    if (clear(v)) return v;
  }
  // From the turn alone (v·side: no forward speed, clear) toward v, the last clear point.
  const Vec2 turnOnly = v.dot(side) * side;
  double lo = 0.0;
  double hi = 1.0;
  for (int n = 0; n < 40; ++n) {
    const double mid = 0.5 * (lo + hi);
    if (clear(turnOnly + (v - turnOnly) * mid))
      lo = mid;
    else
      hi = mid;
  }
  return turnOnly + (v - turnOnly) * lo;
}

}  // namespace cov
