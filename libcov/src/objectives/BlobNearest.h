// Algorithm 1, line 25: the eroded points go to the blob of the nearest objective's point.
#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Objective.h>

#include <vector>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// Each eroded point (w.eroded) joins the π_j of its nearest point of Π, nearest in the exact
/// Euclidean distance between cell centres, ties to the oldest objective (lowest index); points
/// are compared against Π as it was before any of them joined it (docs/MODEL.md §6). The
/// objective's cell count, error and box grow with it. Nothing when Ψ is empty.
void joinNearestBlobs(const CoverageMap& map, std::vector<Objective>& objectives, Workspace& w);

}  // namespace cov::blob
