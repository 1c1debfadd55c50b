#include <cov/objectives/NearestUncoveredSelector.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cov {

namespace {

// p's cell, clamped to the grid: the search starts there even for an agent off the grid
// (D_p = R², docs/MODEL.md §4).
CellIndex clampedCell(const Domain& d, const Vec2& p) {
  const Domain::Geometry& g = d.geometry();
  const double fx = std::floor((p.x() - g.xMin) / g.resolution);
  const double fy = std::floor((p.y() - g.yMin) / g.resolution);
  // Clamp in double first: a far-away (or infinite) p must not overflow the int conversion.
  const double cx = std::clamp(fx, 0.0, static_cast<double>(d.sizeX() - 1));
  const double cy = std::clamp(fy, 0.0, static_cast<double>(d.sizeY() - 1));
  return {static_cast<int>(cx), static_cast<int>(cy)};
}

}  // namespace

std::optional<CellIndex> nearestUncoveredCell(const CoverageMap& map, double tolerance,
                                              const Vec2& p) {
  const Domain& d = map.domain();
  if (d.sizeX() <= 0 || d.sizeY() <= 0 || !std::isfinite(p.x()) || !std::isfinite(p.y())) {
    return std::nullopt;
  }
  const double h = d.resolution();
  const CellIndex c0 = clampedCell(d, p);
  const int kMax =
      std::max(std::max(c0.cx, d.sizeX() - 1 - c0.cx), std::max(c0.cy, d.sizeY() - 1 - c0.cy));

  std::optional<CellIndex> best;
  double bestD2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](int cx, int cy) {
    if (!isUncovered(map, d.linearIndex(cx, cy), tolerance)) return;
    const double d2 = (d.cellCentre(cx, cy) - p).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      best = CellIndex{cx, cy};
    }
  };

  for (int k = 0; k <= kMax; ++k) {
    // Every cell of ring k differs from c0 by k in one axis, so its centre is at least
    // (k − ½)·h from p along that axis (also when p is off the grid and c0 was clamped).
    const double ringMin = (k - 0.5) * h;
    if (best && ringMin > 0.0 && ringMin * ringMin > bestD2) break;
    const int x0 = std::max(c0.cx - k, 0);
    const int x1 = std::min(c0.cx + k, d.sizeX() - 1);
    // Rows cy0 − k and cy0 + k, whole width of the ring.
    for (const int cy : {c0.cy - k, c0.cy + k}) {
      if (cy < 0 || cy >= d.sizeY()) continue;
      for (int cx = x0; cx <= x1; ++cx) consider(cx, cy);
      if (k == 0) break;  // ring 0 is one cell: do not visit it twice
    }
    // Columns cx0 − k and cx0 + k, without the corners already visited.
    const int y0 = std::max(c0.cy - k + 1, 0);
    const int y1 = std::min(c0.cy + k - 1, d.sizeY() - 1);
    for (const int cx : {c0.cx - k, c0.cx + k}) {
      if (k == 0 || cx < 0 || cx >= d.sizeX()) continue;
      for (int cy = y0; cy <= y1; ++cy) consider(cx, cy);
    }
  }
  return best;
}

NearestUncoveredSelector::NearestUncoveredSelector(const ObjectiveParams& params)
    : params_(params) {
  checkTolerance(params.tolerance, "NearestUncoveredSelector");
}

void NearestUncoveredSelector::update(const CoverageMap& map, const std::vector<Vec2>& agents,
                                      std::vector<ObjectiveAssignment>& out) {
  const Domain& d = map.domain();
  out.assign(agents.size(), ObjectiveAssignment{});
  objectives_.clear();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::optional<CellIndex> cell = nearestUncoveredCell(map, params_.tolerance, agents[i]);
    if (!cell) continue;
    const std::size_t index = d.linearIndex(cell->cx, cell->cy);
    out[i].point = d.cellCentre(cell->cx, cell->cy);
    out[i].objectiveId = -1;

    Objective o;
    o.id = -1;
    o.position = *out[i].point;
    o.cell = *cell;
    o.cells = 1;
    const double e = d.target(index) - map.value(index);
    o.error = d.phi(index) * e * e * d.cellArea();  // eq. (2) over this one cell
    o.born = map.time();
    objectives_.push_back(o);
  }
}

}  // namespace cov
