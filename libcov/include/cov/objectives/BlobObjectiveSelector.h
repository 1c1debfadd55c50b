#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Assignment.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <memory>
#include <string>
#include <vector>

namespace cov {

namespace blob {
struct Workspace;  // the images and tables, in src/objectives/BlobWorkspace.h
}

/// How line 16 of Algorithm 1 labels D_blob's connected components (docs/MODEL.md §6). Both
/// ways give the same components in the same order, so the same objectives and owners; they
/// differ in speed, and in the order in which a new objective's error is summed (its pixels in
/// fill order or in raster order: equal to rounding, and summed again in raster order at the
/// next update).
enum class BlobLabelling {
  automatic,  //!< dense when D_blob fills at least ¼ of a bounding box of 4096 cells or more
  sparse,     //!< always a flood fill over the list of D_blob's pixels
  dense,      //!< always OpenCV's labelling of D_blob's bounding box
};

/// How the flags of π⁰ are found at each update (docs/MODEL.md §6, "The incremental scan").
/// Both give the same flags, so the same objectives, owners and errors, bit for bit.
enum class BlobScan {
  incremental,  //!< only the map's tiles that may have changed since the last update
  full,         //!< every cell at every update
};

/// Algorithm 1 (Section III): global objectives Ψ from blobs of uncovered cells, kept from one
/// update to the next with the cells π_j they stand for, then handed to the agents by the
/// rule named in ObjectiveParams::assignment (docs/MODEL.md §6).
///
/// The image work (labelling, erosion, nearest blob) is done on the pixels of D_blob only, not
/// on whole images: after one branch-free pass over the grid for π⁰ and one over the runs of Π
/// for its errors, the cost follows what is uncovered and unclaimed. Each step has a file of its
/// own (src/objectives/BlobWorkspace.h lists them). Images follow the grid: row = cy, column =
/// cx, one pixel per cell. The buffers are kept between updates, so an update on a map of the
/// same size allocates nothing once they have grown.
class BlobObjectiveSelector : public ObjectiveSelector {
 public:
  /// @param labelling how line 16 labels D_blob (a choice of speed only, BlobLabelling)
  /// @param scan how π⁰ is found (a choice of speed only, BlobScan)
  /// @throw std::invalid_argument on an unknown assignment, a tolerance outside
  ///        kToleranceRange or a negative merge distance.
  explicit BlobObjectiveSelector(const ObjectiveParams& params,
                                 BlobLabelling labelling = BlobLabelling::automatic,
                                 BlobScan scan = BlobScan::incremental);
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
  /// How many of them labelled with OpenCV (the dense path of BlobLabelling).
  int lastDensePasses() const { return lastDensePasses_; }
  /// How many of the map's tiles the last update scanned for π⁰ (BlobScan).
  std::size_t lastTilesScanned() const;

 private:
  void assignAgents(const CoverageMap& map, const std::vector<Vec2>& agents,
                    std::vector<ObjectiveAssignment>& out);

  ObjectiveParams params_;
  AssignmentRule rule_;
  BlobLabelling labelling_;
  int nextId_{0};
  int lastBlobPasses_{0};
  int lastDensePasses_{0};
  std::vector<Objective> objectives_;  // Ψ, oldest first
  std::vector<int> assigned_;          // per agent: objective index
  std::vector<std::size_t> ranking_;   // assignObjectives()'s buffer
  std::unique_ptr<blob::Workspace> work_;
};

}  // namespace cov
