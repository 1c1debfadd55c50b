// Algorithm 1, lines 15–24: blob passes over D_blob until it is empty.
#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/Objective.h>

#include <vector>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// While D_blob is not empty: label it (line 16, BlobLabelling.h); each component whose
/// centroid's cell is in it becomes an objective at the centroid, its pixels its π_j
/// (lines 17–20, docs/MODEL.md §6); the rest is eroded (line 23, BlobErosion.h). New
/// objectives are appended to `objectives` with ids from `nextId` on. w.listed says whether
/// D_blob is listed for the first pass, which labels with OpenCV when it is not. Each later
/// pass labels what is left as OpenCV would on the bounding box of the previous pass's
/// rejected components, so that the components come in the same order.
/// How many blob passes a search ran (1 + the erosions), and how many of them OpenCV labelled.
struct BlobPasses {
  int total{0};
  int dense{0};
};
/// @return the passes it ran
BlobPasses searchBlobs(const CoverageMap& map, BlobLabelling labelling, int& nextId,
                       std::vector<Objective>& objectives, Workspace& w);

}  // namespace cov::blob
