#include <cov/core/Domain.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "util/ImageFile.h"

namespace cov {

Domain::Domain(const Geometry& g) : geometry_(g) {
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) {
    std::ostringstream os;
    os << "Domain: resolution=" << g.resolution << " must be > 0";
    throw std::invalid_argument(os.str());
  }
  if (!(g.xMax > g.xMin) || !(g.yMax > g.yMin)) {
    std::ostringstream os;
    os << "Domain: extent [" << g.xMin << ", " << g.xMax << "] x [" << g.yMin << ", " << g.yMax
       << "] is empty";
    throw std::invalid_argument(os.str());
  }
  const double one = 1.0;
  const std::uint8_t in = 1;
  phi_.setSize(g.xMin, g.xMax, g.yMin, g.yMax, g.resolution, &one);
  target_.setSize(g.xMin, g.xMax, g.yMin, g.yMax, g.resolution, &one);
  mask_.setSize(g.xMin, g.xMax, g.yMin, g.yMax, g.resolution, &in);
  sizeX_ = static_cast<int>(phi_.getSizeX());
  sizeY_ = static_cast<int>(phi_.getSizeY());
  if (sizeX_ <= 0 || sizeY_ <= 0) throw std::invalid_argument("Domain: the grid has no cells");
  // MRPT rounds the extent to whole cells: keep the geometry it actually made.
  geometry_.xMax = phi_.getXMax();
  geometry_.yMax = phi_.getYMax();
  occupied_.assign(cellCount(), 0);
  refreshSums();
}

std::optional<CellIndex> Domain::cellAt(const Vec2& p) const {
  const double fx = std::floor((p.x() - geometry_.xMin) / geometry_.resolution);
  const double fy = std::floor((p.y() - geometry_.yMin) / geometry_.resolution);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < sizeX_ && fy < sizeY_)) return std::nullopt;
  return CellIndex{static_cast<int>(fx), static_cast<int>(fy)};
}

void Domain::setPhi(double value) {
  if (!(value > 0.0 && value <= 1.0)) {
    std::ostringstream os;
    os << "Domain::setPhi(): value=" << value << " is outside (0, 1]";
    throw std::invalid_argument(os.str());
  }
  phi_.fill(value);
  refreshSums();
}

void Domain::setTarget(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream os;
    os << "Domain::setTarget(): value=" << value << " must be > 0";
    throw std::invalid_argument(os.str());
  }
  target_.fill(value);
  refreshSums();
}

namespace {

// The one reader of every PNG a domain loads: the grey levels, or the error naming the file.
cv::Mat readGreyPng(const std::string& path) {
  cv::Mat img = readGreyImage(path);
  if (img.empty()) throw std::runtime_error("Domain: cannot read image '" + path + "'");
  return img;
}

// The pixel nearest cell (cx, cy)'s centre, the image stretched over the sizeX × sizeY grid;
// image row 0 is the top of the domain (high y). On an image of the grid's size, pixel
// (sizeY − 1 − cy, cx).
std::uint8_t pixelAt(const cv::Mat& img, int sizeX, int sizeY, int cx, int cy) {
  const int row =
      std::min(img.rows - 1, static_cast<int>((sizeY - 1 - cy + 0.5) * img.rows / sizeY));
  const int col = std::min(img.cols - 1, static_cast<int>((cx + 0.5) * img.cols / sizeX));
  return img.at<std::uint8_t>(row, col);
}

}  // namespace

void Domain::loadGreyPng(const std::string& path, double lo, double hi, ScalarGrid& out) const {
  const cv::Mat img = readGreyPng(path);
  for (int cy = 0; cy < sizeY_; ++cy)
    for (int cx = 0; cx < sizeX_; ++cx) {
      const double grey = pixelAt(img, sizeX_, sizeY_, cx, cy) / 255.0;
      out.begin()[static_cast<std::ptrdiff_t>(linearIndex(cx, cy))] = lo + grey * (hi - lo);
    }
}

void Domain::loadPhiPng(const std::string& path, double lo, double hi) {
  if (!(lo > 0.0 && lo <= hi && hi <= 1.0)) {
    std::ostringstream os;
    os << "Domain::loadPhiPng(): range [" << lo << ", " << hi << "] is not within (0, 1]";
    throw std::invalid_argument(os.str());
  }
  loadGreyPng(path, lo, hi, phi_);
  refreshSums();
}

void Domain::loadTargetPng(const std::string& path, double lo, double hi) {
  if (!(lo > 0.0 && lo <= hi) || !std::isfinite(hi)) {
    std::ostringstream os;
    os << "Domain::loadTargetPng(): range [" << lo << ", " << hi << "] needs 0 < lo <= hi";
    throw std::invalid_argument(os.str());
  }
  loadGreyPng(path, lo, hi, target_);
  refreshSums();
}

void Domain::loadMaskPng(const std::string& path) {
  ScalarGrid grey(geometry_.xMin, geometry_.xMax, geometry_.yMin, geometry_.yMax,
                  geometry_.resolution);
  loadGreyPng(path, 0.0, 1.0, grey);
  auto g = grey.begin();
  auto o = occupied_.begin();
  for (auto m = mask_.begin(); m != mask_.end(); ++m, ++g, ++o) *m = (*g >= 0.5 && !*o) ? 1 : 0;
  refreshSums();
}

std::size_t Domain::checkedIndex(const char* caller, int cx, int cy) const {
  if (!onGrid(cx, cy)) {
    std::ostringstream os;
    os << "Domain::" << caller << "(): cell (" << cx << ", " << cy << ") is off the " << sizeX_
       << "x" << sizeY_ << " grid";
    throw std::out_of_range(os.str());
  }
  return linearIndex(cx, cy);
}

void Domain::setInside(int cx, int cy, bool in) {
  const std::size_t i = checkedIndex("setInside", cx, cy);
  mask_.begin()[static_cast<std::ptrdiff_t>(i)] = in && !occupied(i) ? 1 : 0;
  refreshSums();
}

void Domain::loadObstaclesPng(const std::string& path) {
  const cv::Mat img = readGreyPng(path);
  if (img.cols != sizeX_ || img.rows != sizeY_) {
    std::ostringstream os;
    os << "the image is " << img.cols << "x" << img.rows << " pixels, the grid " << sizeX_ << "x"
       << sizeY_ << " cells: draw one pixel a cell";
    throw std::invalid_argument(os.str());
  }
  for (int cy = 0; cy < sizeY_; ++cy)
    for (int cx = 0; cx < sizeX_; ++cx) {
      const std::size_t i = linearIndex(cx, cy);
      occupied_[i] = pixelAt(img, sizeX_, sizeY_, cx, cy) < 128 ? 1 : 0;
      if (occupied_[i]) mask_.begin()[static_cast<std::ptrdiff_t>(i)] = 0;
    }
  refreshSums();
}

void Domain::setOccupied(int cx, int cy, bool occupied) {
  const std::size_t i = checkedIndex("setOccupied", cx, cy);
  occupied_[i] = occupied ? 1 : 0;
  if (occupied) mask_.begin()[static_cast<std::ptrdiff_t>(i)] = 0;
  refreshSums();
}

void Domain::refreshSums() {
  occupiedCount_ = static_cast<std::size_t>(std::count(occupied_.begin(), occupied_.end(), 1));
  insideCount_ = 0;
  phiIntegral_ = 0.0;
  invTarget_.resize(cellCount());
  insideWeight_.resize(cellCount());
  for (std::size_t i = 0; i < cellCount(); ++i) {
    invTarget_[i] = 1.0 / target(i);
    insideWeight_[i] = inside(i) ? 1.0 : 0.0;
  }
  uncoveredError_ = 0.0;
  uniformFields_ = true;
  bool first = true;
  for (std::size_t i = 0; i < cellCount(); ++i) {
    if (!inside(i)) continue;
    if (first) {
      uniformPhi_ = phi(i);
      uniformTarget_ = target(i);
      first = false;
    }
    uniformFields_ = uniformFields_ && phi(i) == uniformPhi_ && target(i) == uniformTarget_;
    ++insideCount_;
    phiIntegral_ += phi(i);
    uncoveredError_ += phi(i) * target(i) * target(i);
  }
  phiIntegral_ *= cellArea();
  uncoveredError_ *= cellArea();
}

}  // namespace cov
