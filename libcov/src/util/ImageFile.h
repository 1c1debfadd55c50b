// Reading the scenario's images (masks, target and priority maps, obstacles).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace cov {

/// cv::imread(path, cv::IMREAD_GRAYSCALE): an 8-bit grey image, empty when the file is not
/// one OpenCV can read. OpenCV's imgcodecs library is opened on the first call, not linked:
/// it pulls in about a hundred other libraries (GDAL, GDCM, OpenEXR, ...) whose loading took
/// 60-170 ms of every program's start here, and only a scenario that names an image needs
/// it. @throw std::runtime_error when the library or its imread cannot be found.
cv::Mat readGreyImage(const std::string& path);

}  // namespace cov
