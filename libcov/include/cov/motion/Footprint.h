#pragma once

#include <cov/action/ActionShape.h>
#include <cov/core/CoverageMap.h>
#include <cov/core/CoveragePatch.h>
#include <cov/core/Types.h>

#include <vector>

namespace cov {

/// The integrals over an agent's footprint Ω_i ∩ D_x that the power and motion laws need,
/// all in the footprint measure dμ = dx/(πR²) with σ renormalised to ∫σ dμ = 1 (docs/MODEL.md §1).
struct FootprintIntegrals {
  double weightedError{0.0};  //!< I = ∫ B Φ σ (Λ* − Λ) dμ, the base of eq. (6)
  double varsigma{0.0};       //!< ς = ∫ Φ σ (Λ* − Λ)/Λ* dμ, eq. (12)
  Vec2 gradient{0, 0};        //!< ∇_p I (eq. 8 without its scalar factor; docs/MODEL.md §3)
  double normaliser{0.0};  //!< ∫_{Ω∩D_x} σ dμ before renormalising (1 inside, < 1 at edges)
  int cells{0};            //!< cells of Ω ∩ D_x
};

/// Evaluates an agent's footprint on a map: one pass over the cells whose centre lies within
/// R of p (docs/MODEL.md §5), O(πR²/h²) — no work outside the disk's rows.
class Footprint {
 public:
  /// Integrals at p. Also writes σ (before renormalising: σ̃ = σ/normaliser) into `sigma`, a
  /// patch over the footprint's bounding box, so that the deposit K·σ̃·gain is one scaling of
  /// it; `sigma` keeps its capacity between calls, so the hot path does not allocate.
  /// With `sight` (the line-of-sight option, docs/MODEL.md §10) on a domain with obstacles,
  /// a cell out of p's sight weighs 0, as a cell outside D_x: no action, no error; `sight` is
  /// the caller's buffer for the weights, grown once. Adds O(πR²/h² · R/h) cell reads.
  static FootprintIntegrals evaluate(const CoverageMap& map, const ActionShape& shape,
                                     double radius, const Vec2& p, CoveragePatch& sigma,
                                     std::vector<double>* sight = nullptr);
};

}  // namespace cov
