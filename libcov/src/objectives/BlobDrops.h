// Algorithm 1, lines 1–13: objectives dropped, their points released.
#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Objective.h>

#include <vector>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// Lines 1–5: drop ψ_j ∈ π⁰, and (docs/MODEL.md §6) objectives with nothing left to cover.
/// Lines 6–13: of two objectives closer than `mergeDistance` (R), drop the younger
/// (docs/MODEL.md §6; the paper's loop as printed drops both). Oldest first, so an objective is
/// dropped only for one that stays. A dropped objective's points are released: the uncovered
/// ones join D_blob (w.blobCount, w.blobBox, and w.pixels when w.listed).
///
/// ψ_j's cell is in π_j (its centroid pixel, claimed with its blob), and π_j loses no cell
/// while it lives: an objective whose ψ_j is uncovered still has something to cover, so the
/// first test settles both, and |π_j| is still the count it had after the last update.
void dropObjectives(std::vector<Objective>& objectives, double mergeDistance, Workspace& w);

/// The error of eq. (2) over each π_j that stays, without h², into w.objError.
void sumRegionErrors(const CoverageMap& map, Workspace& w);

}  // namespace cov::blob
