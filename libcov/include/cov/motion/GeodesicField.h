// The global law around obstacles (docs/MODEL.md §10): the shortest path on the free grid to
// an objective, as a distance field, and the direction of its descent from a robot.
#pragma once

#include <cov/core/Domain.h>
#include <cov/core/Types.h>
#include <cov/motion/MotionLaw.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace cov {

/// The distance field of one objective over the drivable cells of a domain with obstacles: a
/// cell is drivable when it is not occupied and a body of radius r at its centre keeps the
/// wall guard's clearance (cells outside the mask are drivable: they may be driven over).
/// Dijkstra on the 8-connected grid, steps h and √2·h, a diagonal step only when both cells
/// beside it are drivable (the body does not cut a wall's corner). All arrays are sized at
/// construction: nothing allocates afterwards.
class GeodesicField {
 public:
  GeodesicField(std::shared_ptr<const Domain> domain, double bodyRadius);

  const Domain& domain() const { return *domain_; }
  double bodyRadius() const { return bodyRadius_; }
  bool drivable(std::size_t index) const { return drivable_[index] != 0; }

  /// The field of `goal`: started again when the goal differs from the last one (once per
  /// objective update). Dijkstra then runs on as guide() needs it, so that the field costs
  /// O(M log M) over an objective's life for the M cells nearer the goal than the robot
  /// came, at most the N drivable cells. A goal off the grid or in an occupied cell leaves
  /// no field (guide() then has nothing to say).
  void setGoal(const Vec2& goal);
  /// The geodesic distance from cell i's centre to the goal (+∞ when unreachable or no
  /// field), Dijkstra run on until that cell is settled.
  double distance(std::size_t index);

  /// The pull of the goal at p (its distance: the path's length from p): toward the goal
  /// itself when the straight segment to it is clear for the body (wide open all along, or
  /// within `lookahead` cells); else toward the farthest cell, at most `lookahead` cells down
  /// the field's descent from p, that the body reaches in a straight clear line. Nothing when
  /// p sees no drivable neighbour with a finite distance. Costs O(|goal − p|/h) cell reads
  /// and O(lookahead) obstacleDistance() tests at most; allocates nothing.
  std::optional<GlobalPull> guide(const Vec2& p, int lookahead);

 private:
  static constexpr double kUnreached = std::numeric_limits<double>::infinity();
  static constexpr std::int32_t kSettled = -2;  // heapAt_ of a cell whose distance is final
  void expand();
  bool settled(std::size_t index) const;
  bool openLine(const Vec2& a, const Vec2& b) const;   // a sufficient test, O(|b − a|/h)
  bool clearPath(const Vec2& a, const Vec2& b) const;  // exact
  void heapPush(std::int32_t cell);
  void heapSift(std::size_t at);
  std::int32_t heapPop();

  std::shared_ptr<const Domain> domain_;
  double bodyRadius_;
  double clearance_;
  std::vector<std::uint8_t> drivable_;
  std::vector<std::uint8_t> open_;  // drivable for a body of radius r + h
  std::vector<double> dist_;
  std::vector<std::int32_t> next_;  // the neighbour down the field (−1: the goal's cell)
  std::vector<std::int32_t> heap_;  // an indexed binary heap on dist_
  std::vector<std::int32_t> heapAt_;
  std::size_t heapSize_{0};
  std::optional<Vec2> goal_;
  std::int32_t goalCell_{-1};
};

}  // namespace cov
