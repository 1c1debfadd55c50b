#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <optional>
#include <string>
#include <vector>

namespace cov {

/// Whether a cell is uncovered: inside D_x and (Λ* − Λ) > 𝔗·Λ* (the complement of π⁰,
/// Section III).
inline bool isUncovered(const CoverageMap& map, std::size_t index, double tolerance) {
  const Domain& d = map.domain();
  if (!d.inside(index)) return false;
  const double target = d.target(index);
  return target - map.value(index) > tolerance * target;
}

/// The uncovered cell whose centre is nearest to p (Euclidean), or nothing when every cell is
/// covered. p may lie off the grid.
///
/// Searches square rings of cells around p's cell (clamped to the grid) and stops once a ring
/// cannot hold anything nearer than the best found: a cell k rings away is at least (k − ½)·h
/// from p. Cost O(d²/h²) for a nearest cell at distance d, O(cells) only when little is
/// uncovered and far away. Equal distances go to the first cell met (ring order, then row-major).
std::optional<CellIndex> nearestUncoveredCell(const CoverageMap& map, double tolerance,
                                              const Vec2& p);

/// The rule of [12] (Section III): every agent heads for its nearest uncovered cell centre.
/// Simpler than Algorithm 1 and, the paper says, less effective.
class NearestUncoveredSelector : public ObjectiveSelector {
 public:
  /// @throw std::invalid_argument when params.tolerance is outside kToleranceRange.
  explicit NearestUncoveredSelector(const ObjectiveParams& params);

  std::string name() const override { return "nearest_uncovered"; }

  /// Entry i is agent i's nearest uncovered cell centre with objectiveId −1 (no objective
  /// stands behind it), or no point when every cell is covered.
  void update(const CoverageMap& map, const std::vector<Vec2>& agents,
              std::vector<ObjectiveAssignment>& out) override;

  /// One entry per agent that was given a point, in agent order (id −1, cells 1, the error of
  /// that one cell); two agents may share a cell.
  const std::vector<Objective>& objectives() const override { return objectives_; }

 private:
  ObjectiveParams params_;
  std::vector<Objective> objectives_;
};

}  // namespace cov
