#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/net/KeyframeAssembly.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/Repair.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace cov::net {

/// A copy of Λ kept from the deltas on the bus (an agent's or the coordinator's map).
///
/// Lockstep: the map moves from tick k-1 to k only when the deltas of step k-1 of every
/// contributor named by tick_t k are here; it then decays by dt and adds them in increasing
/// agent id, the order of Mission::step, so the copy equals the in-process map bit for bit.
/// Realtime: the map moves to each tick as it comes and adds whatever deltas are due, a late
/// one aged by its stamp (CoverageMap::applyPatch).
/// A replica that starts after tick 0 rebuilds itself from a keyframe, then the newer deltas.
///
/// The deltas are held in a ring per agent of repairWindowSteps(dt) slots (slot step % size,
/// docs/ARCHITECTURE.md "Repair"): those waiting to be applied, those applied (so that a copy
/// is told from a late repaired delta) and those known to be missing (asked for). A warm ring
/// allocates nothing: a delta is copied into its slot's patch.
class MapReplica {
 public:
  MapReplica(std::shared_ptr<const Domain> domain, double A, double B, double dt, int agents,
             Mode mode);

  /// The replica of a process that saw tick 0: Λ = 0 at t = 0.
  void startEmpty();
  bool synced() const { return tick_ >= 0; }
  std::int64_t tick() const { return tick_; }  //!< the step index of the map's time; -1 unsynced
  const CoverageMap& map() const { return map_; }

  /// Buffers a delta (or, realtime and due, applies it at once). Realtime: the sender's
  /// previous delta (`prev_tick`) is expected; missing, it is marked so (expect()).
  /// @return whether that marked a delta missing
  bool addDelta(const coverage_delta_t& msg, double now = 0.0);
  /// The same for one's own deposit (it is not waited for from the bus).
  void addDeposit(int agent, std::int64_t tick, const CoveragePatch& patch);

  /// Tries to bring the map to m.tick. @return true when the map is at m.tick.
  /// `force` (lockstep): go on without the deltas that have not come (lost on the bus; the
  /// caller decides when to give up waiting), counting them in missingDeltas().
  bool advanceTo(const tick_t& m, bool force = false);
  /// Lockstep, m being the next tick: the contributors of m whose delta of the map's step has
  /// not come (into `out`, cleared first; no allocation once warm). @return how many.
  std::size_t missingContributors(const tick_t& m, std::vector<int>& out) const;

  /// Realtime: agent's delta of `step` exists (a later delta's prev_tick, a status' last
  /// delta); unless held, applied, or older than what the map was built from, it is marked
  /// missing since `now`. A missing slot that a newer step needs is a loss (takeLoss).
  /// @return whether it was marked missing now
  bool expect(int agent, std::int64_t step, double now);
  /// Deltas marked missing now.
  std::size_t missingCount() const { return missingCount_; }
  /// Calls f(agent, step, since) for each missing delta, in agent order (agents × window
  /// slots visited: call it only when missingCount() > 0).
  template <class F>
  void forEachMissing(F f) const {
    for (std::size_t i = 0; i < held_.size() && missingCount_ > 0; ++i)
      if (held_[i].state == Held::kMissing)
        f(static_cast<int>(i / window_), held_[i].step, held_[i].since);
  }
  /// Gives up a missing delta (lost for good): counted in missingDeltas(), a loss.
  void giveUp(int agent, std::int64_t step);
  /// Gives up every missing delta (the end of the mission).
  void giveUpAll();
  /// Missing deltas that came (repaired).
  std::int64_t repaired() const { return repaired_; }
  /// Realtime, after the last tick: applies every delta that is due (late arrivals).
  void applyDue();

  /// Adds a keyframe tile; when an unsynced replica completes a keyframe whose every tile was
  /// published after `notBeforeUtime`, it syncs from it. @return true when it synced now
  /// (lastKeyframe() is the one it synced from).
  bool addTile(const map_tile_t& msg, std::int64_t notBeforeUtime);
  const KeyframeAssembly& lastKeyframe() const { return kf_; }

  /// The keyframe of the current map, in tiles of side `tileSize`, each with `poses` (the
  /// poses of the map's tick; header fields unset).
  std::vector<map_tile_t> keyframe(std::int64_t number, int tileSize,
                                   const std::vector<pose_t>& poses) const;

  /// The last step of each agent whose delta is in the map (-1: none).
  const std::vector<std::int64_t>& appliedTicks() const { return applied_; }
  /// Deltas that arrived too late to be applied in lockstep (not part of the truth).
  std::int64_t lateDiscarded() const { return lateDiscarded_; }
  /// Deltas applied after their due tick (realtime).
  std::int64_t lateApplied() const { return lateApplied_; }
  /// Deltas a forced advance went on without.
  std::int64_t missingDeltas() const { return missing_; }
  /// Copies of a delta already held or applied (a repair answered twice, a re-sent tick's
  /// re-sent delta), ignored.
  std::int64_t duplicates() const { return duplicates_; }
  /// Whether the map has missed something since the last call (a forced advance without a
  /// delta, or lockstep ticks that never came): the copy differs from the truth until it is
  /// rebuilt. Clears the flag.
  bool takeLoss() {
    const bool l = loss_;
    loss_ = false;
    return l;
  }
  /// Forgets the map: the replica is unsynced and rebuilds itself from the next keyframe
  /// (addTile) and the buffered deltas, as a replica that started late.
  void desync();

 private:
  struct Held {
    enum State { kEmpty, kPending, kDone, kMissing };
    State state{kEmpty};
    std::int64_t step{-1};
    double since{0.0};  // kMissing: when it was found missing [s]
    CoveragePatch patch;
  };
  Held& slot(int agent, std::int64_t step) {
    return held_[static_cast<std::size_t>(agent) * window_ +
                 static_cast<std::size_t>(step) % window_];
  }
  const Held& slot(int agent, std::int64_t step) const {
    return held_[static_cast<std::size_t>(agent) * window_ +
                 static_cast<std::size_t>(step) % window_];
  }
  /// The slot `step` of `agent` is to be written into, or nullptr for a copy of one held
  /// (counted duplicate) or one not to be applied (counted lateDiscarded); an older step
  /// still pending or missing in the slot it takes over is a loss.
  Held* admit(int agent, std::int64_t step);
  /// The written slot: applied when its step is already in the map (realtime), else pending.
  void place(int agent, Held& h);
  void stepDecay();
  void apply(int agent, std::int64_t tick, const CoveragePatch& p);
  void applyHeld(int agent, Held& h);
  /// Lockstep, the map past `step`: the deposits of `step` still pending are not part of the
  /// truth (not a contributor's).
  void dropPending(std::int64_t step);
  /// The map moved from tick `from`: applies the pending deposits that became due.
  void applyDueSince(std::int64_t from);

  CoverageMap map_;
  double dt_;
  int agents_;
  Mode mode_;
  std::int64_t tick_{-1};
  std::size_t window_;
  std::vector<Held> held_;            // agents × window_, slot step % window_
  std::vector<std::int64_t> newest_;  // the newest step taken of each agent
  std::vector<std::int64_t> base_;    // steps <= base_ are in the map it was built from
  std::size_t pendingCount_{0};
  std::size_t missingCount_{0};
  std::int64_t repaired_{0};
  std::vector<std::int64_t> applied_;
  std::int64_t lateDiscarded_{0};
  std::int64_t lateApplied_{0};
  std::int64_t missing_{0};
  std::int64_t duplicates_{0};
  bool loss_{false};
  KeyframeAssembly kf_;  // the keyframe being gathered while unsynced
};

/// Writes Λ as text: "sizeX sizeY time" then one value per line (%.17g), row-major.
void writeMapFile(const std::string& path, const CoverageMap& map);

}  // namespace cov::net
