#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Assignment.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <memory>
#include <string>
#include <vector>

namespace cov {

/// Algorithm 1 (Section III): global objectives Ψ from blobs of uncovered cells, kept from one
/// update to the next with the cells π_j they stand for, then handed to the agents by the
/// rule named in ObjectiveParams::assignment (docs/MODEL.md §6).
///
/// The image work (labelling, erosion, nearest blob) is done here on the pixels of D_blob only,
/// not on whole images: after one branch-free pass over the grid for π⁰ and one over the runs
/// of Π for its errors, the cost follows what is uncovered and unclaimed. Images follow the grid: row = cy, column = cx, one pixel per cell.
/// The buffers are kept between updates, so an update on a map of the same size allocates
/// nothing once they have grown.
class BlobObjectiveSelector : public ObjectiveSelector {
 public:
  /// @throw std::invalid_argument on an unknown assignment, a tolerance outside
  ///        kToleranceRange or a negative merge distance.
  explicit BlobObjectiveSelector(const ObjectiveParams& params);
  ~BlobObjectiveSelector() override;
  BlobObjectiveSelector(const BlobObjectiveSelector&) = delete;
  BlobObjectiveSelector& operator=(const BlobObjectiveSelector&) = delete;

  std::string name() const override { return "blobs"; }

  /// One pass of Algorithm 1 at the map's time, then the assignment. When no objective exists
  /// (possible by symmetry, Section III) agent i gets its nearest uncovered cell with
  /// objectiveId −1; when nothing is uncovered, no point. A map over another Domain than the
  /// last update's starts from an empty Ψ.
  void update(const CoverageMap& map, const std::vector<Vec2>& agents,
              std::vector<ObjectiveAssignment>& out) override;

  /// Ψ after the last update, oldest first (increasing id).
  const std::vector<Objective>& objectives() const override { return objectives_; }

  /// The index into objectives() of the objective whose π_j holds cell (cx, cy) after the last
  /// update, or −1 (outside D_x, covered and never claimed, or no update yet).
  int ownerOf(int cx, int cy) const;

  /// How many blob detections the last update ran (line 16: 1 + the erosions of line 23).
  int lastBlobPasses() const { return lastBlobPasses_; }

 private:
  struct Buffers;  // the images and tables, in the .cpp

  ObjectiveParams params_;
  AssignmentRule rule_;
  int nextId_{0};
  int lastBlobPasses_{0};
  std::vector<Objective> objectives_;  // Ψ, oldest first
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace cov
