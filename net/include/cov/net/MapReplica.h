#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/net/KeyframeAssembly.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>

#include <cstdint>
#include <map>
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
class MapReplica {
 public:
  MapReplica(std::shared_ptr<const Domain> domain, double A, double B, double dt, int agents,
             Mode mode);

  /// The replica of a process that saw tick 0: Λ = 0 at t = 0.
  void startEmpty();
  bool synced() const { return tick_ >= 0; }
  std::int64_t tick() const { return tick_; }  //!< the step index of the map's time; -1 unsynced
  const CoverageMap& map() const { return map_; }

  /// Buffers a delta (or, realtime and due, applies it at once).
  void addDelta(const coverage_delta_t& msg);
  /// The same for one's own deposit (it is not waited for from the bus).
  void addDeposit(int agent, std::int64_t tick, const CoveragePatch& patch);

  /// Tries to bring the map to m.tick. @return true when the map is at m.tick.
  /// `force` (lockstep): go on without the deltas that have not come (lost on the bus; the
  /// caller decides when to give up waiting), counting them in missingDeltas().
  bool advanceTo(const tick_t& m, bool force = false);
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
  void stepDecay();
  void apply(int agent, std::int64_t tick, const CoveragePatch& p);

  CoverageMap map_;
  double dt_;
  int agents_;
  Mode mode_;
  std::int64_t tick_{-1};
  std::map<std::int64_t, std::map<int, CoveragePatch>> pending_;  // tick -> agent -> deposit
  std::vector<std::int64_t> applied_;
  std::int64_t lateDiscarded_{0};
  std::int64_t lateApplied_{0};
  std::int64_t missing_{0};
  bool loss_{false};
  KeyframeAssembly kf_;  // the keyframe being gathered while unsynced
};

/// Writes Λ as text: "sizeX sizeY time" then one value per line (%.17g), row-major.
void writeMapFile(const std::string& path, const CoverageMap& map);

}  // namespace cov::net
