#include "objectives/BlobErosion.h"

#include <algorithm>

namespace cov::blob {

namespace {

// Whether the pixel at padded index p keeps its place: its 8 neighbours are in D_blob.
bool survivesErosion(const std::uint8_t* blob, int p, int stride) {
  const int offsets[8] = {-stride - 1, -stride, -stride + 1, -1, 1, stride - 1, stride, stride + 1};
  bool keep = true;
  for (const int o : offsets) keep = keep && blob[p + o] != 0;
  return keep;
}

// The points eroded from `firstEroded` on leave D_blob; what stays is the next pass's list.
void finishErosion(Workspace& w, std::size_t firstEroded) {
  for (std::size_t k = firstEroded; k < w.eroded.size(); ++k) {
    w.blob[static_cast<std::size_t>(w.eroded[k].p)] = 0;
  }
  w.pixels.swap(w.nextPixels);
}

}  // namespace

void erodeRejected(Workspace& w) {
  w.nextPixels.clear();
  const std::size_t firstEroded = w.eroded.size();
  for (const std::size_t k : w.rejected) {
    const Component& c = w.components[k];
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const Px& q = w.componentPixels[i];
      (survivesErosion(w.blob.data(), q.p, w.stride) ? w.nextPixels : w.eroded).push_back(q);
    }
  }
  finishErosion(w, firstEroded);
}

// An accepted component never touches a rejected one (they would be one component), so
// clearing the first on the way does not change the erosion of the second.
void claimAndErodeDense(const CoverageMap& map, const Box& roi, Workspace& w) {
  const Domain& d = map.domain();
  const double* target = d.targetData();
  const double* phi = d.phiData();
  w.nextPixels.clear();
  const std::size_t firstEroded = w.eroded.size();
  std::fill(w.labelError.begin(), w.labelError.end(), 0.0);
  std::uint8_t* bl = w.blob.data();
  for (int y = roi.y0; y <= roi.y1; ++y) {
    const int prow = w.padded(0, y);
    const int* lrow = w.label.data() + prow;
    std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w.cols) +
                    static_cast<std::size_t>(roi.x0);
    for (int x = roi.x0; x <= roi.x1; ++x, ++i) {
      const int l = lrow[x];
      if (l == 0) continue;
      const int sl = w.labelSlot[static_cast<std::size_t>(l)];
      const int p = prow + x;
      if (sl >= 0) {
        bl[p] = 0;
        w.owner[i] = sl;
        const double e = target[i] - map.value(i);
        w.labelError[static_cast<std::size_t>(l)] += phi[i] * e * e;
        continue;
      }
      (survivesErosion(bl, p, w.stride) ? w.nextPixels : w.eroded).push_back(Px{p, x, y});
    }
  }
  finishErosion(w, firstEroded);
}

}  // namespace cov::blob
