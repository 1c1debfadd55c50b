// Algorithm 1, line 16: the 8-connected components of D_blob (docs/MODEL.md §6), with each
// one's area, coordinate sums and bounding box, in the order OpenCV numbers them.
//
// Two ways, the same components in the same order: a pass on a sparse D_blob (few pixels for
// their bounding box, the incremental case) works from the list of its pixels by a flood fill;
// a pass on a dense one labels the box with OpenCV and works row by row, where OpenCV's
// block-based labelling beats the flood fill's scattered access. BlobLabelling chooses.
#pragma once

#include <cov/objectives/BlobObjectiveSelector.h>

#include <cstddef>

#include "objectives/BlobWorkspace.h"

namespace cov::blob {

/// Whether a pass over `count` pixels of D_blob in the box `box` labels with OpenCV.
bool labelsDense(BlobLabelling labelling, std::size_t count, const Box& box);

/// The components of the pixels listed in w.pixels, numbered (w.order) as
/// cv::connectedComponentsWithStats numbers them on the image whose top-left pixel is
/// (originX, originY); each one's pixels in w.componentPixels.
void labelSparse(Workspace& w, int originX, int originY);

/// The components of D_blob within `roi`, by cv::connectedComponents, their labels in the
/// label image; ordered (w.order) as labelSparse() orders them with origin (roi.x0, roi.y0).
void labelDense(Workspace& w, const Box& roi);

}  // namespace cov::blob
