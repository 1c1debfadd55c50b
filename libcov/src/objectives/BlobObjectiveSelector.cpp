#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>

#include <algorithm>
#include <stdexcept>

#include "objectives/BlobDrops.h"
#include "objectives/BlobGridScan.h"
#include "objectives/BlobLabelling.h"
#include "objectives/BlobNearest.h"
#include "objectives/BlobSearch.h"
#include "objectives/BlobWorkspace.h"

namespace cov {

BlobObjectiveSelector::BlobObjectiveSelector(const ObjectiveParams& params, BlobLabelling labelling,
                                             BlobScan scan)
    : params_(params),
      rule_(assignmentRuleFromName(params.assignment)),
      labelling_(labelling),
      work_(std::make_unique<blob::Workspace>()) {
  work_->alwaysFull = scan == BlobScan::full;
  checkTolerance(params.tolerance, "BlobObjectiveSelector");
  if (!(params.mergeDistance >= 0.0)) {
    throw std::invalid_argument("BlobObjectiveSelector: mergeDistance=" +
                                std::to_string(params.mergeDistance) + " is negative");
  }
}

BlobObjectiveSelector::~BlobObjectiveSelector() = default;

std::size_t BlobObjectiveSelector::lastTilesScanned() const { return work_->lastTilesScanned; }

int BlobObjectiveSelector::ownerOf(int cx, int cy) const {
  const blob::Workspace& w = *work_;
  if (cx < 0 || cy < 0 || cx >= w.cols || cy >= w.rows) return -1;
  const int s = w.owner[static_cast<std::size_t>(cy * w.cols + cx)];
  return s < 0 ? -1 : w.slotIndex[static_cast<std::size_t>(s)];
}

void BlobObjectiveSelector::update(const CoverageMap& map, const std::vector<Vec2>& agents,
                                   std::vector<ObjectiveAssignment>& out) {
  blob::Workspace& w = *work_;
  if (w.domain != map.domainPtr()) {
    // π_j are cells of one grid: they mean nothing on another. Ids keep increasing.
    w.reset(map.domainPtr(), params_.bodyRadius);
    objectives_.clear();
  }
  // π⁰ (Section III) and line 14's D_blob = D_x − Π − π⁰ as Π stands before the drops; listed
  // when the first blob pass is to flood-fill it.
  blob::scanGrid(map, params_.tolerance, w);
  w.listed = !blob::labelsDense(labelling_, w.blobCount, w.blobBox);
  w.pixels.clear();
  if (w.listed) blob::listBlob(w);
  // Lines 1–13: covered and too-close objectives dropped (docs/MODEL.md §6), their points
  // released into D_blob, which completes line 14; the error over each π_j that stays.
  blob::dropObjectives(objectives_, params_.mergeDistance, w);
  blob::sumRegionErrors(map, w);
  // Lines 15–24: new objectives from the blobs whose centroid is inside them, erosion of the
  // rest (docs/MODEL.md §6: 8-connectivity, zero border).
  const blob::BlobPasses passes = blob::searchBlobs(map, labelling_, nextId_, objectives_, w);
  lastBlobPasses_ = passes.total;
  lastDensePasses_ = passes.dense;
  // Line 25: the eroded points to the nearest blob (docs/MODEL.md §6).
  blob::joinNearestBlobs(map, objectives_, w);
  // The error of eq. (2) over π_j, for the assignment.
  const double cellArea = map.domain().cellArea();
  for (std::size_t j = 0; j < objectives_.size(); ++j) {
    objectives_[j].error = w.objError[j] * cellArea;
  }
  // Without an objective the eroded points stay in no π_j: uncovered cells that the next
  // scan must find wherever they are.
  if (objectives_.empty()) w.fullScan = true;
  assignAgents(map, agents, out);
}

// The assignment (docs/MODEL.md §6) by the rule named in the parameters; with no objective
// (possible by symmetry, Section III) the nearest uncovered point until it breaks.
void BlobObjectiveSelector::assignAgents(const CoverageMap& map, const std::vector<Vec2>& agents,
                                         std::vector<ObjectiveAssignment>& out) {
  const blob::Workspace& w = *work_;
  const Domain& d = map.domain();
  out.assign(agents.size(), ObjectiveAssignment{});
  if (objectives_.empty()) {
    if (std::find(w.uncovered.begin(), w.uncovered.end(), 1) == w.uncovered.end()) return;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::optional<CellIndex> c = nearestUncoveredCell(map, params_.tolerance, agents[i]);
      if (c) out[i].point = d.cellCentre(c->cx, c->cy);
    }
    return;
  }
  assignObjectives(rule_, agents, objectives_, assigned_, ranking_);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Objective& o = objectives_[static_cast<std::size_t>(assigned_[i])];
    out[i].point = o.position;
    out[i].objectiveId = o.id;
  }
}

}  // namespace cov
