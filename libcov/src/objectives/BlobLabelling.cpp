#include "objectives/BlobLabelling.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "util/Lanes.h"

namespace cov::blob {

namespace {

// In automatic mode a pass labels with OpenCV when D_blob fills at least 1/kDenseFraction of a
// bounding box of at least kDenseMinArea pixels.
constexpr std::size_t kDenseFraction = 4;
constexpr std::size_t kDenseMinArea = 4096;

// The 3×3 neighbourhood of the label image around `centre` (row stride s) that holds
// `unvisited`: bit 3·(dy + 1) + (dx + 1). Reads one label past the neighbourhood's right
// column on each row (the label image's slack keeps the last row's read inside it).
unsigned unvisitedAround(const int* centre, int s, int unvisited) {
  const auto row3 = [&](const int* left) COV_LANES_INLINE_LAMBDA {
    return lanes::bits(lanes::load<lanes::I4>(left) == unvisited) & 7u;
  };
  return row3(centre - s - 1) | row3(centre - 1) << 3 | row3(centre + s - 1) << 6;
}

// OpenCV's 8-way labelling (Spaghetti, BBDT) scans 2×2 blocks in raster order and numbers a
// component by the first block holding one of its pixels: the key of a pixel (x, y) relative to
// the image's origin is the raster index of its block.
std::int64_t blockKey(int x, int y, std::int64_t blocksPerRow) {
  return static_cast<std::int64_t>(y >> 1) * blocksPerRow + (x >> 1);
}

void sortComponents(Workspace& w) {
  w.order.resize(w.components.size());
  for (std::size_t k = 0; k < w.order.size(); ++k) w.order[k] = k;
  std::sort(w.order.begin(), w.order.end(), [&](std::size_t a, std::size_t b) {
    return w.components[a].key < w.components[b].key;
  });
}

}  // namespace

bool labelsDense(BlobLabelling labelling, std::size_t count, const Box& box) {
  switch (labelling) {
    case BlobLabelling::sparse:
      return false;
    case BlobLabelling::dense:
      return true;
    case BlobLabelling::automatic:
      break;
  }
  const std::size_t area = box.area();
  return area >= kDenseMinArea && count * kDenseFraction >= area;
}

// A flood fill that visits the listed pixels only. Components are numbered as OpenCV numbers
// them (blockKey()), so that objectives are created, and get their ids, in the same order as
// with OpenCV. Centroids are those of OpenCV too: integer sums over the pixels relative to the
// origin, divided by the area.
void labelSparse(Workspace& w, int originX, int originY) {
  if (w.nextLabel > std::numeric_limits<int>::max() - static_cast<int>(w.pixels.size()) - 2) {
    std::fill(w.label.begin(), w.label.end(), 0);
    w.nextLabel = 1;
  }
  // The listed pixels are all of D_blob. They are marked with a label of their own, never
  // used before: a neighbour is an unvisited pixel of D_blob when it holds that mark, one
  // test instead of one on the blob image and one on the label image.
  const int unvisited = w.nextLabel++;
  int* lab = w.label.data();
  for (const Px& q : w.pixels) lab[q.p] = unvisited;
  const int s = w.stride;
  // The 3×3 neighbourhood, bit b = 3·(dy + 1) + (dx + 1): the 8 neighbours in raster order.
  const int offsets[9] = {-s - 1, -s, -s + 1, -1, 0, 1, s - 1, s, s + 1};
  const int dxs[9] = {-1, 0, 1, -1, 0, 1, -1, 0, 1};
  const int dys[9] = {-1, -1, -1, 0, 0, 0, 1, 1, 1};
  const std::int64_t blocksPerRow = w.cols / 2 + 1;
  // The queue of the breadth-first fill, whose pixels stay as the components' pixels: sized
  // once for all of D_blob (it only grows), filled through a pointer.
  if (w.componentPixels.size() < w.pixels.size()) w.componentPixels.resize(w.pixels.size());
  Px* queue = w.componentPixels.data();
  std::size_t tail = 0;
  w.components.clear();
  for (const Px& seed : w.pixels) {
    if (lab[seed.p] != unvisited) continue;
    const int l = w.nextLabel++;
    const std::size_t begin = tail;
    lab[seed.p] = l;
    queue[tail++] = seed;
    for (std::size_t head = begin; head < tail; ++head) {
      const Px px = queue[head];
      // The unvisited neighbours, taken in raster order (the fill's order, which sets the
      // order of the pixels and so of the error sums). The pixel itself is visited.
      for (unsigned around = unvisitedAround(lab + px.p, s, unvisited); around != 0;
           around &= around - 1) {
        const int k = __builtin_ctz(around);
        const int q = px.p + offsets[k];
        lab[q] = l;
        queue[tail++] = Px{q, px.x + dxs[k], px.y + dys[k]};
      }
    }
    // Its statistics, in a loop of their own (with the fill's, they do not fit the registers).
    Component c{};
    c.begin = begin;
    c.end = tail;
    c.area = tail - begin;
    c.label = l;
    c.box = Box::empty();
    c.key = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = begin; k < tail; ++k) {
      const int x = queue[k].x - originX;
      const int y = queue[k].y - originY;
      c.sumX += x;
      c.sumY += y;
      c.key = std::min(c.key, blockKey(x, y, blocksPerRow));
      c.box.add(x, y);
    }
    c.box = Box{c.box.x0 + originX, c.box.y0 + originY, c.box.x1 + originX, c.box.y1 + originY};
    w.components.push_back(c);
  }
  sortComponents(w);
}

// Row by row over runs of one label, each component's area, box, coordinate sums relative to
// the box's origin and key, as in labelSparse(). Components are ordered by key, not by OpenCV's
// numbering, so the order does not depend on which labelling algorithm OpenCV picks.
void labelDense(Workspace& w, const Box& roi) {
  const int width = roi.x1 - roi.x0 + 1;
  const int height = roi.y1 - roi.y0 + 1;
  const auto step = static_cast<std::size_t>(w.stride);
  const std::size_t origin = static_cast<std::size_t>(w.padded(roi.x0, roi.y0));
  cv::Mat image(height, width, CV_8U, w.blob.data() + origin, step);
  cv::Mat labels(height, width, CV_32S, w.label.data() + origin, step * sizeof(int));
  const int n = cv::connectedComponents(image, labels, 8, CV_32S);  // 0: the background
  CV_Assert(labels.data == reinterpret_cast<uchar*>(w.label.data() + origin));
  const std::int64_t blocksPerRow = w.cols / 2 + 1;
  w.components.assign(static_cast<std::size_t>(std::max(n - 1, 0)), Component{});
  for (std::size_t k = 0; k < w.components.size(); ++k) {
    Component& c = w.components[k];
    c.label = static_cast<int>(k) + 1;
    c.box = Box::empty();
    c.key = std::numeric_limits<std::int64_t>::max();
  }
  for (int y = 0; y < height; ++y) {
    const int* row = w.label.data() + origin + static_cast<std::size_t>(y) * step;
    int x = 0;
    while (x < width) {
      const int l = row[x];
      if (l == 0) {
        ++x;
        continue;
      }
      const int a = x;
      while (x < width && row[x] == l) ++x;
      const std::int64_t len = x - a;  // the run [a, x)
      Component& c = w.components[static_cast<std::size_t>(l - 1)];
      c.area += static_cast<std::size_t>(len);
      c.sumX += len * (a + x - 1) / 2;
      c.sumY += len * y;
      c.key = std::min(c.key, blockKey(a, y, blocksPerRow));
      c.box.add(roi.x0 + a, roi.y0 + y);
      c.box.add(roi.x0 + x - 1, roi.y0 + y);
    }
  }
  // Labels only grow: the next sparse pass must see these as older.
  w.nextLabel = std::max(w.nextLabel, n);
  sortComponents(w);
}

}  // namespace cov::blob
