#include "objectives/BlobWorkspace.h"

#include <cov/core/CoverageMap.h>
#include <cov/motion/WallGuard.h>

namespace cov::blob {

void Workspace::reset(const std::shared_ptr<const Domain>& d, double bodyRadius) {
  domain = d;
  drivable.clear();
  if (d->hasObstacles()) drivable = drivableCells(*d, bodyRadius);
  rows = d->sizeY();
  cols = d->sizeX();
  stride = cols + 2;
  const auto n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const auto np = static_cast<std::size_t>(rows + 2) * static_cast<std::size_t>(stride);
  owner.assign(n + kOwnerSentinels, -1);
  std::fill(owner.begin() + static_cast<std::ptrdiff_t>(n), owner.end(), kEndOfOwners);
  uncovered.assign(n, 0);
  rowSpan.resize(static_cast<std::size_t>(rows));
  const auto tiles =
      static_cast<std::size_t>((cols + CoverageMap::kTile - 1) >> CoverageMap::kTileShift) *
      static_cast<std::size_t>((rows + CoverageMap::kTile - 1) >> CoverageMap::kTileShift);
  tileWrites.assign(tiles, 0);
  tileCrossing.assign(tiles, 0.0);
  fullScan = true;
  blob.assign(np, 0);
  label.assign(np + kLabelSlack, 0);
  nextLabel = 1;
  slotIndex.clear();
  freeSlots.clear();
  slotError.clear();
  objSlot.clear();
  objBox.clear();
  objError.clear();
}

int Workspace::allocateSlot(int index) {
  if (freeSlots.empty()) {
    slotIndex.push_back(index);
    slotError.push_back(0.0);
    return static_cast<int>(slotIndex.size()) - 1;
  }
  const int s = freeSlots.back();
  freeSlots.pop_back();
  slotIndex[static_cast<std::size_t>(s)] = index;
  return s;
}

}  // namespace cov::blob
