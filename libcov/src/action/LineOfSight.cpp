#include <cov/action/LineOfSight.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace cov {

bool inSight(const Domain& d, const Vec2& p, int cx, int cy) {
  const Domain::Geometry& g = d.geometry();
  const double h = g.resolution;
  const double fx = std::floor((p.x() - g.xMin) / h);
  const double fy = std::floor((p.y() - g.yMin) / h);
  if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return false;  // far off (or not finite)
  int ix = static_cast<int>(fx);
  int iy = static_cast<int>(fy);
  const Vec2 to = d.cellCentre(cx, cy) - p;
  // Amanatides–Woo: t along the segment (0 at p, 1 at the centre) of the next x and y cell
  // boundaries, and the t between boundaries.
  const double inf = std::numeric_limits<double>::infinity();
  const int sx = to.x() > 0.0 ? 1 : -1;
  const int sy = to.y() > 0.0 ? 1 : -1;
  double tx = to.x() != 0.0 ? (g.xMin + (ix + (sx > 0 ? 1 : 0)) * h - p.x()) / to.x() : inf;
  double ty = to.y() != 0.0 ? (g.yMin + (iy + (sy > 0 ? 1 : 0)) * h - p.y()) / to.y() : inf;
  const double dtx = to.x() != 0.0 ? h / std::abs(to.x()) : inf;
  const double dty = to.y() != 0.0 ? h / std::abs(to.y()) : inf;
  // Every step moves one cell toward (cx, cy) in x or in y; the bound stops a rounding loop.
  for (int n = std::abs(cx - ix) + std::abs(cy - iy) + 2; n > 0; --n) {
    if (ix == cx && iy == cy) return true;
    if (d.occupied(ix, iy)) return false;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
    } else {
      iy += sy;
      ty += dty;
    }
  }
  return true;
}

void sightWeights(const Domain& d, const Vec2& p, double radius, int x0, int y0, int width,
                  int height, double* out) {
  const double r2 = radius * radius;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int cx = x0 + x;
      const int cy = y0 + y;
      const bool in = d.inside(cx, cy) && (d.cellCentre(cx, cy) - p).squaredNorm() <= r2 &&
                      inSight(d, p, cx, cy);
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x] = in ? 1.0 : 0.0;
    }
}

}  // namespace cov
