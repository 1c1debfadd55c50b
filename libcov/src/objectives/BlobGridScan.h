// π⁰ and D_blob in one pass over the grid (Section III, Algorithm 1's input and line 14).
#pragma once

#include <cov/core/CoverageMap.h>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// π⁰: covered when (Λ* − Λ) ≤ 𝔗·Λ*. Row by row, the uncovered cells (w.uncovered) and D_blob
/// (line 14: D_blob = D_x − Π − π⁰, the uncovered cells in no π_j) in the blob image, with
/// D_blob's count, its span in each row and its bounding box (w.blobCount, w.rowSpan,
/// w.blobBox). One branch-free pass: no branch per cell.
void scanGrid(const CoverageMap& map, double tolerance, Workspace& w);

/// D_blob as found by scanGrid(), listed in raster order into w.pixels.
void listBlob(Workspace& w);

}  // namespace cov::blob
