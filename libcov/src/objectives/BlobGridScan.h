// π⁰ and D_blob in one pass over the grid (Section III, Algorithm 1's input and line 14).
#pragma once

#include <cov/core/CoverageMap.h>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// π⁰: covered when (Λ* − Λ) ≤ 𝔗·Λ*. Row by row, the uncovered cells (w.uncovered) and D_blob
/// (line 14: D_blob = D_x − Π − π⁰, the uncovered cells in no π_j) in the blob image, with
/// D_blob's count, its span in each row and its bounding box (w.blobCount, w.rowSpan,
/// w.blobBox). One branch-free pass: no branch per cell.
///
/// Only over the map's tiles that may have changed since the last scan (docs/MODEL.md §6,
/// "The incremental scan"): those written into (their write count moved), and those holding a
/// covered cell that may have decayed past the tolerance (their crossing time has come); the
/// flags of every other tile are as a scan would set them: uncovered cells stay uncovered
/// while Λ only decays, covered ones stay covered before the crossing time, and no pixel of
/// D_blob lies there (every uncovered cell ended the last update in a π_j, else the scan is
/// full). The same flags, count, spans and box as a scan of every cell. O(tiles) to pick them,
/// plus O(the picked tiles' cells).
void scanGrid(const CoverageMap& map, double tolerance, Workspace& w);

/// D_blob as found by scanGrid(), listed in raster order into w.pixels.
void listBlob(Workspace& w);

}  // namespace cov::blob
