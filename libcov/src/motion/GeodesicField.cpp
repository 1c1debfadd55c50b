#include <cov/motion/GeodesicField.h>
#include <cov/motion/WallGuard.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace cov {

namespace {

struct Step {
  int dx, dy;
  double length;  // [cells]
};
constexpr double kDiagonal = 1.4142135623730951;
constexpr std::array<Step, 8> kSteps{{{1, 0, 1.0},
                                      {-1, 0, 1.0},
                                      {0, 1, 1.0},
                                      {0, -1, 1.0},
                                      {1, 1, kDiagonal},
                                      {-1, 1, kDiagonal},
                                      {1, -1, kDiagonal},
                                      {-1, -1, kDiagonal}}};

}  // namespace

GeodesicField::GeodesicField(std::shared_ptr<const Domain> domain, double bodyRadius)
    : domain_(std::move(domain)), bodyRadius_(bodyRadius) {
  if (!domain_) throw std::invalid_argument("GeodesicField: no domain");
  const Domain& d = *domain_;
  clearance_ = wallClearance(d, bodyRadius_);
  const std::size_t n = d.cellCount();
  drivable_ = drivableCells(d, bodyRadius_);
  open_ = drivableCells(d, bodyRadius_ + d.resolution());
  dist_.assign(n, kUnreached);
  next_.assign(n, -1);
  heap_.assign(n, 0);
  heapAt_.assign(n, -1);
}

bool GeodesicField::openLine(const Vec2& a, const Vec2& b) const {
  // Points every h/2 from a to b, each in an open cell: a point of the segment is within h/4
  // of one, which is within h/√2 of its cell's centre, so within 0.96h < h of an open centre,
  // whose disc of radius r + h is clear: the body is clear all along.
  const Domain& d = *domain_;
  const double length = (b - a).norm();
  if (!std::isfinite(length)) return false;
  const int n = static_cast<int>(std::ceil(2.0 * length / d.resolution()));
  for (int k = 0; k <= n; ++k) {
    const Vec2 q = n > 0 ? a + (b - a) * (static_cast<double>(k) / n) : a;
    const std::optional<CellIndex> c = d.cellAt(q);
    if (!c || !open_[d.linearIndex(c->cx, c->cy)]) return false;
  }
  return true;
}

bool GeodesicField::clearPath(const Vec2& a, const Vec2& b) const {
  return openLine(a, b) || !(obstacleDistance(*domain_, a, b, clearance_) < clearance_);
}

void GeodesicField::heapSift(std::size_t at) {
  // Up, then down: the entry at `at` has a new key.
  const std::int32_t cell = heap_[at];
  const double key = dist_[static_cast<std::size_t>(cell)];
  while (at > 0) {
    const std::size_t parent = (at - 1) / 2;
    const std::int32_t pc = heap_[parent];
    if (!(dist_[static_cast<std::size_t>(pc)] > key)) break;
    heap_[at] = pc;
    heapAt_[static_cast<std::size_t>(pc)] = static_cast<std::int32_t>(at);
    at = parent;
  }
  for (;;) {
    std::size_t child = 2 * at + 1;
    if (child >= heapSize_) break;
    if (child + 1 < heapSize_ && dist_[static_cast<std::size_t>(heap_[child + 1])] <
                                     dist_[static_cast<std::size_t>(heap_[child])])
      ++child;
    const std::int32_t cc = heap_[child];
    if (!(dist_[static_cast<std::size_t>(cc)] < key)) break;
    heap_[at] = cc;
    heapAt_[static_cast<std::size_t>(cc)] = static_cast<std::int32_t>(at);
    at = child;
  }
  heap_[at] = cell;
  heapAt_[static_cast<std::size_t>(cell)] = static_cast<std::int32_t>(at);
}

void GeodesicField::heapPush(std::int32_t cell) {
  const std::int32_t at = heapAt_[static_cast<std::size_t>(cell)];
  if (at >= 0) return heapSift(static_cast<std::size_t>(at));  // decrease-key
  heap_[heapSize_] = cell;
  heapSift(heapSize_++);
}

std::int32_t GeodesicField::heapPop() {
  const std::int32_t top = heap_[0];
  heapAt_[static_cast<std::size_t>(top)] = kSettled;
  if (--heapSize_ > 0) {
    heap_[0] = heap_[heapSize_];
    heapSift(0);
  }
  return top;
}

void GeodesicField::setGoal(const Vec2& goal) {
  if (goal_ && *goal_ == goal) return;
  goal_ = goal;
  const Domain& d = *domain_;
  std::fill(dist_.begin(), dist_.end(), kUnreached);
  std::fill(next_.begin(), next_.end(), -1);
  std::fill(heapAt_.begin(), heapAt_.end(), -1);
  heapSize_ = 0;
  goalCell_ = -1;
  const std::optional<CellIndex> g = d.cellAt(goal);
  if (!g || d.occupied(g->cx, g->cy)) return;
  goalCell_ = static_cast<std::int32_t>(d.linearIndex(g->cx, g->cy));
  dist_[static_cast<std::size_t>(goalCell_)] = (d.cellCentre(g->cx, g->cy) - goal).norm();
  heapPush(goalCell_);
}

void GeodesicField::expand() {
  // One step of Dijkstra from the goal's cell (reached even when a body does not fit at its
  // centre): settle the nearest cell, relax its 8 neighbours.
  const Domain& d = *domain_;
  const double h = d.resolution();
  const std::int32_t c = heapPop();
  const int cx = c % d.sizeX();
  const int cy = c / d.sizeX();
  const double dc = dist_[static_cast<std::size_t>(c)];
  for (const Step& s : kSteps) {
    const int nx = cx + s.dx;
    const int ny = cy + s.dy;
    if (!d.onGrid(nx, ny)) continue;
    const std::size_t ni = d.linearIndex(nx, ny);
    if (!drivable_[ni] || heapAt_[ni] == kSettled) continue;
    if (s.dx != 0 && s.dy != 0 &&
        (!drivable_[d.linearIndex(cx + s.dx, cy)] || !drivable_[d.linearIndex(cx, cy + s.dy)]))
      continue;
    const double dn = dc + s.length * h;
    if (dn < dist_[ni]) {
      dist_[ni] = dn;
      next_[ni] = c;
      heapPush(static_cast<std::int32_t>(ni));
    }
  }
}

double GeodesicField::distance(std::size_t index) {
  while (heapAt_[index] != kSettled && heapSize_ > 0) expand();
  return heapAt_[index] == kSettled ? dist_[index] : kUnreached;
}

bool GeodesicField::settled(std::size_t index) const { return heapAt_[index] == kSettled; }

std::optional<GlobalPull> GeodesicField::guide(const Vec2& p, int lookahead) {
  if (goalCell_ < 0) return std::nullopt;
  const Domain& d = *domain_;
  const Vec2 goal = *goal_;
  const double h = d.resolution();
  const auto toward = [&](const Vec2& to, double rest) -> std::optional<GlobalPull> {
    const Vec2 v = to - p;
    const double n = v.norm();
    if (!(n > 0.0)) return std::nullopt;
    return GlobalPull{v / n, n + rest};
  };
  // The goal in open view (O(|goal − p|/h) cells), or near and in clear view: eq. (11).
  if (openLine(p, goal) || ((goal - p).norm() <= lookahead * h && clearPath(p, goal)))
    return toward(goal, 0.0);
  const std::optional<CellIndex> pc = d.cellAt(p);
  if (!pc) return std::nullopt;
  // Dijkstra runs on only as far as p needs (docs/MODEL.md §10): until a cell of p's 3 × 3
  // block is settled, then 3h beyond it, so that each of the 9 that can be on a shortest way
  // has its final distance. A robot heading for its goal only meets settled cells after that.
  const auto blockSettled = [&] {
    double m = kUnreached;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (d.onGrid(pc->cx + dx, pc->cy + dy)) {
          const std::size_t i = d.linearIndex(pc->cx + dx, pc->cy + dy);
          if (settled(i)) m = std::min(m, dist_[i]);
        }
    return m;
  };
  double nearest = blockSettled();
  while (nearest == kUnreached && heapSize_ > 0) {
    expand();
    nearest = blockSettled();
  }
  while (heapSize_ > 0 && dist_[static_cast<std::size_t>(heap_[0])] <= nearest + 3.0 * h) expand();
  // The start of the descent: p's cell or a neighbour the body reaches straight, the one
  // with the shortest way on (9 obstacleDistance() tests at most).
  std::int32_t start = -1;
  double best = kUnreached;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = pc->cx + dx;
      const int ny = pc->cy + dy;
      if (!d.onGrid(nx, ny)) continue;
      const std::size_t ni = d.linearIndex(nx, ny);
      if (!settled(ni)) continue;
      const double way = dist_[ni] + (d.cellCentre(nx, ny) - p).norm();
      if (!(way < best) || !clearPath(p, d.cellCentre(nx, ny))) continue;
      best = way;
      start = static_cast<std::int32_t>(ni);
    }
  if (start < 0) return std::nullopt;
  // Down the field: the farthest cell within `lookahead` steps that p sees, tried from the
  // far end (in open space the first try).
  std::int32_t chain = start;
  int steps = 0;
  while (steps < lookahead && next_[static_cast<std::size_t>(chain)] >= 0) {
    chain = next_[static_cast<std::size_t>(chain)];
    ++steps;
  }
  const bool reachesGoal = next_[static_cast<std::size_t>(chain)] < 0;
  if (reachesGoal && clearPath(p, goal)) return toward(goal, 0.0);
  for (int k = steps; k > 0; --k) {
    std::int32_t c = start;
    for (int j = 0; j < k; ++j) c = next_[static_cast<std::size_t>(c)];
    const Vec2 centre = d.cellCentre(static_cast<std::size_t>(c));
    if (clearPath(p, centre)) return toward(centre, dist_[static_cast<std::size_t>(c)]);
  }
  return toward(d.cellCentre(static_cast<std::size_t>(start)),
                dist_[static_cast<std::size_t>(start)]);
}

}  // namespace cov
