// Reading the scenario's images (masks, target and priority maps, obstacles).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace cov {

/// The PNG at `path` as an 8-bit grey image: grey as it is (1, 2 and 4 bits widened, 16 bits
/// narrowed to their high byte), colour (RGB or a palette) weighted 0.299 R + 0.587 G +
/// 0.114 B, alpha dropped: pixel for pixel what OpenCV's imread(path, IMREAD_GRAYSCALE) gives.
/// Empty when the file cannot be opened or is not a valid PNG. Read with libpng: OpenCV's
/// imgcodecs would read it too, but it brings about a hundred other libraries (GDAL, GDCM,
/// OpenEXR, ...) whose loading took 60-170 ms of every program's start here.
cv::Mat readGreyImage(const std::string& path);

}  // namespace cov
