#include "objectives/BlobSearch.h"

#include <cmath>
#include <limits>

#include "objectives/BlobErosion.h"
#include "objectives/BlobLabelling.h"

namespace cov::blob {

namespace {

// Line 16 on D_blob within `roi`, by OpenCV when `dense`, else by a flood fill over its list.
void label(Workspace& w, const Box& roi, bool dense) {
  if (!dense) return labelSparse(w, roi.x0, roi.y0);
  labelDense(w, roi);
  w.labelSlot.assign(w.components.size() + 1, -1);
  w.labelIndex.assign(w.components.size() + 1, -1);
  w.labelError.resize(w.components.size() + 1);
}

// Lines 18–19 for the component c of a pass over `roi`: when the cell of its centroid is in
// it (ψ^f ∈ π^f), a new objective at the centroid, appended with its slot, box and error. A
// sparse pass claims its pixels here (line 20); a dense pass, in claimAndErodeDense().
bool acceptComponent(const CoverageMap& map, const Component& c, const Box& roi, bool dense,
                     int& nextId, std::vector<Objective>& objectives, Workspace& w) {
  const Domain& d = map.domain();
  const double area = static_cast<double>(c.area);
  const double px = static_cast<double>(c.sumX) / area;
  const double py = static_cast<double>(c.sumY) / area;
  // Pixel c spans [c − ½, c + ½) in the centroid's coordinates.
  const int col = static_cast<int>(std::floor(px + 0.5));
  const int row = static_cast<int>(std::floor(py + 0.5));
  if (w.label[static_cast<std::size_t>(w.padded(roi.x0 + col, roi.y0 + row))] != c.label) {
    return false;
  }
  // Cell-centre convention: pixel c is the cell whose centre is at xMin + (c + ½)·h.
  const double h = d.resolution();
  Vec2 position(d.geometry().xMin + (roi.x0 + px + 0.5) * h,
                d.geometry().yMin + (roi.y0 + py + 0.5) * h);
  CellIndex at{roi.x0 + col, roi.y0 + row};
  if (!w.drivable.empty() && !w.drivable[d.linearIndex(at.cx, at.cy)]) {
    // A body does not fit there (docs/MODEL.md §10): the blob's cell nearest the centroid
    // where one does, the first in raster order on a tie; none, and the blob is rejected
    // (eroded like a blob whose centroid is outside it). O(the blob's box).
    double best = std::numeric_limits<double>::infinity();
    for (int y = c.box.y0; y <= c.box.y1; ++y)
      for (int x = c.box.x0; x <= c.box.x1; ++x) {
        if (w.label[static_cast<std::size_t>(w.padded(x, y))] != c.label ||
            !w.drivable[d.linearIndex(x, y)])
          continue;
        const double dx = x - (roi.x0 + px), dy = y - (roi.y0 + py);
        if (dx * dx + dy * dy < best) {
          best = dx * dx + dy * dy;
          at = CellIndex{x, y};
        }
      }
    if (!(best < std::numeric_limits<double>::infinity())) return false;
    position = d.cellCentre(at.cx, at.cy);
  }
  const int index = static_cast<int>(objectives.size());
  const int slot = w.allocateSlot(index);
  Objective o;
  o.id = nextId++;
  o.position = position;
  o.cell = at;
  o.born = map.time();
  o.cells = c.area;
  double error = 0.0;
  if (dense) {
    w.labelSlot[static_cast<std::size_t>(c.label)] = slot;
    w.labelIndex[static_cast<std::size_t>(c.label)] = index;
  }
  const double* target = d.targetData();
  const double* phi = d.phiData();
  for (std::size_t q = c.begin; !dense && q < c.end; ++q) {
    const Px& cell = w.componentPixels[q];
    w.blob[static_cast<std::size_t>(cell.p)] = 0;
    const std::size_t i = w.cellOf(cell);
    w.owner[i] = slot;
    const double e = target[i] - map.value(i);
    error += phi[i] * e * e;
  }
  objectives.push_back(o);
  w.objSlot.push_back(slot);
  w.objBox.push_back(c.box);
  w.objError.push_back(error);
  return true;
}

}  // namespace

BlobPasses searchBlobs(const CoverageMap& map, BlobLabelling labelling, int& nextId,
                       std::vector<Objective>& objectives, Workspace& w) {
  BlobPasses passes;
  w.eroded.clear();
  Box roi = w.blobBox;
  bool dense = !w.listed;
  bool more = w.blobCount > 0;  // line 15
  while (more) {
    label(w, roi, dense);
    ++passes.total;
    passes.dense += dense ? 1 : 0;
    w.rejected.clear();
    Box rejectedBox = Box::empty();
    for (const std::size_t k : w.order) {  // line 17
      const Component& c = w.components[k];
      if (acceptComponent(map, c, roi, dense, nextId, objectives, w)) continue;
      w.rejected.push_back(k);
      rejectedBox.add(c.box);
    }
    if (dense) {
      claimAndErodeDense(map, roi, w);
      for (std::size_t l = 1; l < w.labelIndex.size(); ++l) {
        const int j = w.labelIndex[l];
        if (j >= 0) w.objError[static_cast<std::size_t>(j)] = w.labelError[l];
      }
    }
    more = !w.rejected.empty();
    if (!more) break;  // D_blob is empty
    if (!dense) erodeRejected(w);
    roi = rejectedBox;
    dense = labelsDense(labelling, w.pixels.size(), roi);
  }
  return passes;
}

}  // namespace cov::blob
