#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace cov {

// The images of Algorithm 1, one pixel per cell (row = cy, column = cx), and the small tables
// that go with them. Kept between updates so that an update on the same grid reallocates
// nothing but OpenCV's per-component stats.
struct BlobObjectiveSelector::Buffers {
  std::shared_ptr<const Domain> domain;  // the images' geometry
  cv::Mat owner;      // CV_32S: index into objectives_ of the π_j holding the cell, −1: none
  cv::Mat uncovered;  // CV_8U: 1 inside D_x and outside π⁰
  cv::Mat blob;       // CV_8U: D_blob (lines 14–24)
  cv::Mat labels;     // CV_32S: connected components of D_blob
  cv::Mat stats;      // CV_32S: per component, bounding box and area
  cv::Mat centroids;  // CV_64F: per component, centroid in pixels
  cv::Mat notClaimed;  // CV_8U: 0 on Π, 1 elsewhere: the distance transform's input (line 25)
  cv::Mat distance;   // CV_32F: distance to the nearest Π pixel [pixels]
  cv::Mat nearest;    // CV_32S: label of the nearest Π pixel
  cv::Mat kernel;     // 3×3 rectangle for line 23

  std::vector<std::size_t> uncoveredInBlob;  // per objective: cells of π_j outside π⁰
  std::vector<int> remap;                    // old objective index → new one, −1 dropped
  std::vector<int> labelObjective;           // component label → objective index, −1
  std::vector<int> pixelOwner;               // distance-transform label → objective index
  std::vector<int> assigned;                 // per agent: objective index
  std::vector<Objective> kept;               // Ψ after lines 1–13, swapped into objectives_

  void assignErodedPoints(const cv::Rect& erodedBox);
  bool assignErodedPointsIn(const cv::Rect& erodedBox, const cv::Rect& window, bool whole);
};

namespace {

// Margin of the distance transform's window around the eroded points [pixels]: their nearest
// objective point is nearly always within their own blob's box, a little more is cheap.
constexpr int kNearestMargin = 16;

}  // namespace

// Line 25 of Algorithm 1. A distance transform labelled by the nearest Π pixel gives every
// eroded point its nearest objective point at once (OpenCV's approximate L2 with a 5×5 mask:
// within about 2 % of the Euclidean distance, so near-ties may go either way). It runs on a
// window around the eroded points, widened until the answer is the whole image's.
void BlobObjectiveSelector::Buffers::assignErodedPoints(const cv::Rect& erodedBox) {
  const cv::Rect image(0, 0, owner.cols, owner.rows);
  for (int margin = kNearestMargin;; margin *= 2) {
    const cv::Rect window = cv::Rect(erodedBox.x - margin, erodedBox.y - margin,
                                     erodedBox.width + 2 * margin,
                                     erodedBox.height + 2 * margin) &
                            image;
    const bool whole = window == image;
    if (assignErodedPointsIn(erodedBox, window, whole) || whole) return;
  }
}

// false, and nothing changed, when some eroded point could have a nearer Π point outside the
// window than the one found inside it.
bool BlobObjectiveSelector::Buffers::assignErodedPointsIn(const cv::Rect& erodedBox,
                                                         const cv::Rect& window, bool whole) {
  std::size_t claimed = 0;
  for (int r = window.y; r < window.y + window.height; ++r) {
    const int* own = owner.ptr<int>(r);
    std::uint8_t* nc = notClaimed.ptr<std::uint8_t>(r);
    for (int c = window.x; c < window.x + window.width; ++c) {
      nc[c] = own[c] < 0 ? 1 : 0;
      claimed += own[c] >= 0 ? 1 : 0;
    }
  }
  if (claimed == 0) return false;  // no objective point in sight: widen

  // ROI headers of the full-size buffers: OpenCV writes into them without reallocating.
  cv::Mat notClaimedWin = notClaimed(window);
  cv::Mat distanceWin = distance(window);
  cv::Mat nearestWin = nearest(window);
  cv::distanceTransform(notClaimedWin, distanceWin, nearestWin, cv::DIST_L2, cv::DIST_MASK_5,
                        cv::DIST_LABEL_PIXEL);

  const auto isEroded = [&](int c, int r) {
    return uncovered.at<std::uint8_t>(r, c) != 0 && owner.at<int>(r, c) < 0;
  };
  if (!whole) {
    // A Π point outside the window is at least as far as the window's edge (edges on the
    // image's border hide nothing). 5 % covers the mask's approximation.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const int x1 = window.x + window.width;
    const int y1 = window.y + window.height;
    for (int r = erodedBox.y; r < erodedBox.y + erodedBox.height; ++r) {
      for (int c = erodedBox.x; c < erodedBox.x + erodedBox.width; ++c) {
        if (!isEroded(c, r)) continue;
        const double edge =
            std::min(std::min(window.x > 0 ? c - window.x + 1.0 : kInf,
                              x1 < owner.cols ? static_cast<double>(x1 - c) : kInf),
                     std::min(window.y > 0 ? r - window.y + 1.0 : kInf,
                              y1 < owner.rows ? static_cast<double>(y1 - r) : kInf));
        if (1.05 * static_cast<double>(distance.at<float>(r, c)) >= edge) return false;
      }
    }
  }

  // Each Π pixel has its own label: map labels back to the objective owning the pixel.
  pixelOwner.assign(claimed + 1, -1);
  for (int r = window.y; r < window.y + window.height; ++r) {
    const int* own = owner.ptr<int>(r);
    const int* lab = nearest.ptr<int>(r);
    for (int c = window.x; c < window.x + window.width; ++c) {
      if (own[c] < 0) continue;
      const auto label = static_cast<std::size_t>(lab[c]);
      if (label >= pixelOwner.size()) pixelOwner.resize(label + 1, -1);
      pixelOwner[label] = own[c];
    }
  }
  for (int r = erodedBox.y; r < erodedBox.y + erodedBox.height; ++r) {
    for (int c = erodedBox.x; c < erodedBox.x + erodedBox.width; ++c) {
      if (!isEroded(c, r)) continue;
      const auto label = static_cast<std::size_t>(nearest.at<int>(r, c));
      if (label < pixelOwner.size()) owner.at<int>(r, c) = pixelOwner[label];
    }
  }
  return true;
}

BlobObjectiveSelector::BlobObjectiveSelector(const ObjectiveParams& params)
    : params_(params),
      rule_(assignmentRuleFromName(params.assignment)),
      buffers_(std::make_unique<Buffers>()) {
  if (!(params.tolerance >= 0.0 && params.tolerance <= 1.0)) {
    throw std::invalid_argument("BlobObjectiveSelector: tolerance=" +
                                std::to_string(params.tolerance) + " is outside [0, 1]");
  }
  if (!(params.mergeDistance >= 0.0)) {
    throw std::invalid_argument("BlobObjectiveSelector: mergeDistance=" +
                                std::to_string(params.mergeDistance) + " is negative");
  }
  buffers_->kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
}

BlobObjectiveSelector::~BlobObjectiveSelector() = default;

int BlobObjectiveSelector::ownerOf(int cx, int cy) const {
  const cv::Mat& owner = buffers_->owner;
  if (cx < 0 || cy < 0 || cx >= owner.cols || cy >= owner.rows) return -1;
  return owner.at<int>(cy, cx);
}

void BlobObjectiveSelector::update(const CoverageMap& map, const std::vector<Vec2>& agents,
                                   std::vector<ObjectiveAssignment>& out) {
  Buffers& b = *buffers_;
  const Domain& d = map.domain();
  const int rows = d.sizeY();
  const int cols = d.sizeX();
  const std::size_t n = d.cellCount();
  const double h = d.resolution();
  const double cellArea = d.cellArea();
  const double tolerance = params_.tolerance;

  if (b.domain != map.domainPtr()) {
    // π_j are cells of one grid: they mean nothing on another. Ids keep increasing.
    b.domain = map.domainPtr();
    objectives_.clear();
    b.owner.create(rows, cols, CV_32S);
    b.owner.setTo(cv::Scalar(-1));
    b.uncovered.create(rows, cols, CV_8U);
    b.blob.create(rows, cols, CV_8U);
    b.labels.create(rows, cols, CV_32S);
    b.notClaimed.create(rows, cols, CV_8U);
    b.distance.create(rows, cols, CV_32F);
    b.nearest.create(rows, cols, CV_32S);
  }
  // create() gives continuous images: index = cx + cy·sizeX, as the Domain's grids.
  int* owner = b.owner.ptr<int>(0);
  std::uint8_t* uncovered = b.uncovered.ptr<std::uint8_t>(0);

  // π⁰ (Section III): covered when (Λ* − Λ) ≤ 𝔗·Λ*. Count what is still uncovered in each π_j.
  b.uncoveredInBlob.assign(objectives_.size(), 0);
  std::size_t uncoveredCount = 0;
  const std::uint8_t* mask = d.maskData();
  const double* target = d.targetData();
  for (std::size_t i = 0; i < n; ++i) {
    // As isUncovered(), with the domain's arrays hoisted out of the loop.
    const bool u = mask[i] != 0 && target[i] - map.value(i) > tolerance * target[i];
    uncovered[i] = u ? 1 : 0;
    if (!u) continue;
    ++uncoveredCount;
    if (owner[i] >= 0) ++b.uncoveredInBlob[static_cast<std::size_t>(owner[i])];
  }

  // Lines 1–5: drop ψ_j ∈ π⁰, and (MODEL-NOTES §6) objectives with nothing left to cover.
  // Lines 6–13: of two objectives closer than R, drop the younger (MODEL-NOTES §6; the paper's
  // loop as printed drops both). Oldest first, so an objective is dropped only for one that
  // stays.
  b.remap.assign(objectives_.size(), -1);
  b.kept.clear();
  const double merge2 = params_.mergeDistance * params_.mergeDistance;
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    const Objective& o = objectives_[j];
    if (!uncovered[d.linearIndex(o.cell.cx, o.cell.cy)] || b.uncoveredInBlob[j] == 0) continue;
    const bool tooClose = std::any_of(b.kept.begin(), b.kept.end(), [&](const Objective& k) {
      return (k.position - o.position).squaredNorm() < merge2;
    });
    if (tooClose) continue;
    b.remap[j] = static_cast<int>(b.kept.size());
    b.kept.push_back(o);
  }
  objectives_.swap(b.kept);

  // Release the dropped objectives' points; line 14: D_blob = D_x − Π − π⁰.
  int x0 = cols, x1 = -1, y0 = rows, y1 = -1;  // the bounding box of D_blob
  for (int r = 0; r < rows; ++r) {
    int* own = b.owner.ptr<int>(r);
    const std::uint8_t* unc = b.uncovered.ptr<std::uint8_t>(r);
    std::uint8_t* m = b.blob.ptr<std::uint8_t>(r);
    for (int c = 0; c < cols; ++c) {
      int o = own[c];
      if (o >= 0) own[c] = o = b.remap[static_cast<std::size_t>(o)];
      m[c] = (unc[c] && o < 0) ? 1 : 0;
      if (!m[c]) continue;
      x0 = std::min(x0, c);
      x1 = std::max(x1, c);
      y0 = std::min(y0, r);
      y1 = std::max(y1, r);
    }
  }
  cv::Rect roi = x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);

  // Lines 15–24, on the bounding box of what is left of D_blob: after the first pass only the
  // components whose centroid fell outside them remain, usually a small part of the grid.
  lastBlobPasses_ = 0;
  cv::Rect erodedBox;  // where erosion removed points: within the first rejected box
  while (roi.area() > 0) {
    cv::Mat blobRoi = b.blob(roi);
    cv::Mat labelsRoi = b.labels(roi);
    const int count =
        cv::connectedComponentsWithStats(blobRoi, labelsRoi, b.stats, b.centroids, 8, CV_32S);
    ++lastBlobPasses_;

    b.labelObjective.assign(static_cast<std::size_t>(count), -1);
    bool anyNew = false;
    cv::Rect rejected;
    for (int l = 1; l < count; ++l) {  // label 0 is the background
      const double px = b.centroids.at<double>(l, 0);
      const double py = b.centroids.at<double>(l, 1);
      // Pixel c spans [c − ½, c + ½) in OpenCV's centroid coordinates.
      const int col = static_cast<int>(std::floor(px + 0.5));
      const int row = static_cast<int>(std::floor(py + 0.5));
      const bool centroidInside = col >= 0 && row >= 0 && col < roi.width && row < roi.height &&
                                  labelsRoi.at<int>(row, col) == l;
      if (!centroidInside) {
        const cv::Rect box(
            b.stats.at<int>(l, cv::CC_STAT_LEFT), b.stats.at<int>(l, cv::CC_STAT_TOP),
            b.stats.at<int>(l, cv::CC_STAT_WIDTH), b.stats.at<int>(l, cv::CC_STAT_HEIGHT));
        rejected = rejected.area() > 0 ? (rejected | box) : box;
        continue;
      }
      // Lines 18–19: ψ^f ∈ π^f, a new objective at the centroid (cell-centre convention:
      // pixel c is the cell whose centre is at xMin + (c + ½)·h).
      Objective o;
      o.id = nextId_++;
      o.position = Vec2(d.geometry().xMin + (roi.x + px + 0.5) * h,
                        d.geometry().yMin + (roi.y + py + 0.5) * h);
      o.cell = CellIndex{roi.x + col, roi.y + row};
      o.born = map.time();
      b.labelObjective[static_cast<std::size_t>(l)] = static_cast<int>(objectives_.size());
      objectives_.push_back(o);
      anyNew = true;
    }
    if (anyNew) {
      // Line 19: π_{M+1} = π^f; line 20: D_blob = D_blob − π^f.
      for (int r = 0; r < roi.height; ++r) {
        const int* lab = labelsRoi.ptr<int>(r);
        std::uint8_t* m = blobRoi.ptr<std::uint8_t>(r);
        int* own = b.owner.ptr<int>(roi.y + r) + roi.x;
        for (int c = 0; c < roi.width; ++c) {
          const int j = b.labelObjective[static_cast<std::size_t>(lab[c])];
          if (j < 0) continue;
          own[c] = j;
          m[c] = 0;
        }
      }
    }
    if (rejected.area() == 0) break;  // D_blob is empty
    // Line 23. Everything left of D_blob lies in the rejected components' box, so eroding
    // that box is eroding D_blob. The zero border matters: OpenCV's default border value
    // never erodes a blob that touches the image edge, and the loop would never end
    // (PLATFORM-NOTES, OpenCV).
    roi = cv::Rect(roi.x + rejected.x, roi.y + rejected.y, rejected.width, rejected.height);
    if (erodedBox.area() == 0) erodedBox = roi;  // later boxes lie inside this one
    cv::Mat erodeRoi = b.blob(roi);
    cv::erode(erodeRoi, erodeRoi, b.kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
              cv::Scalar(0));
  }

  // Line 25: the eroded points, uncovered and in no π_j, go to the blob of the nearest
  // objective's point. They all lie in erodedBox.
  if (!objectives_.empty() && erodedBox.area() > 0) b.assignErodedPoints(erodedBox);

  // |π_j| and the error of eq. (2) over π_j, for the assignment. Runs of one owner are summed
  // locally: writing each cell's share straight into objectives_ chains every cell on the
  // previous one's store.
  for (Objective& o : objectives_) {
    o.cells = 0;
    o.error = 0.0;
  }
  const double* phi = d.phiData();
  int runOwner = -1;
  std::size_t runCells = 0;
  double runError = 0.0;
  const auto flush = [&]() {
    if (runOwner < 0) return;
    Objective& o = objectives_[static_cast<std::size_t>(runOwner)];
    o.cells += runCells;
    o.error += runError * cellArea;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const int j = owner[i];
    if (j != runOwner) {
      flush();
      runOwner = j;
      runCells = 0;
      runError = 0.0;
    }
    if (j < 0) continue;
    const double e = target[i] - map.value(i);
    ++runCells;
    runError += phi[i] * e * e;
  }
  flush();

  out.assign(agents.size(), ObjectiveAssignment{});
  if (objectives_.empty()) {
    // Section III: no objective (symmetry): the nearest uncovered point until it breaks.
    if (uncoveredCount == 0) return;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::optional<CellIndex> c = nearestUncoveredCell(map, tolerance, agents[i]);
      if (c) out[i].point = d.cellCentre(c->cx, c->cy);
    }
    return;
  }
  assignObjectives(rule_, agents, objectives_, b.assigned);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Objective& o = objectives_[static_cast<std::size_t>(b.assigned[i])];
    out[i].point = o.position;
    out[i].objectiveId = o.id;
  }
}

}  // namespace cov
