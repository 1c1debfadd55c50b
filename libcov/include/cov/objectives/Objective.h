#pragma once

#include <cov/core/Types.h>

#include <cstddef>
#include <optional>

namespace cov {

/// A global objective ψ_j (Section III): a point to send an agent to, with the region π_j it
/// stands for.
struct Objective {
  int id{-1};            //!< unique over a mission, increasing with creation
  Vec2 position{0, 0};   //!< ψ_j [units]: the centroid of its blob at creation
  CellIndex cell{};      //!< the cell holding ψ_j
  std::size_t cells{0};  //!< |π_j| in cells
  double error{0.0};     //!< Σ_{π_j} Φ (Λ* − Λ)² h² at the last update (eq. 2 over π_j)
  double born{0.0};      //!< creation time [time units]
};

/// What one agent was given: a point to head for, and the objective it belongs to
/// (id −1 for a point that stands for no objective, e.g. a nearest-uncovered cell).
struct ObjectiveAssignment {
  std::optional<Vec2> point;
  int objectiveId{-1};
};

}  // namespace cov
