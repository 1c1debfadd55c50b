// Algorithm 1, line 23: D_blob eroded with a 3×3 element and a zero border (docs/MODEL.md §6):
// a pixel stays when its 3×3 neighbourhood is in D_blob, the image's outside counting as empty
// (OpenCV's default border never erodes a blob that touches the image edge, docs/PLATFORM.md
// "OpenCV"). The points removed are kept in w.eroded for line 25; what stays is the next
// pass's list, w.pixels.
#pragma once

#include <cov/core/CoverageMap.h>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// After a sparse pass: the rejected components' pixels (w.rejected), eroded.
void erodeRejected(Workspace& w);

/// Lines 20 and 23 after a dense pass, row by row over the box `roi`: the pixels of the new
/// objectives (w.labelSlot ≥ 0) leave D_blob for their π_j (their error summed on the way into
/// w.labelError), those of the rejected components are eroded as in erodeRejected().
void claimAndErodeDense(const CoverageMap& map, const Box& roi, Workspace& w);

}  // namespace cov::blob
