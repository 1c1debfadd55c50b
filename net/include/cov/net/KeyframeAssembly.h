#pragma once

#include <cov/core/Domain.h>

#include <cov/map_tile_t.hpp>
#include <cov/pose_t.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace cov::net {

/// Keyframes per tick a sender may publish: a keyframe's number is tick·kKeyframesPerTick +
/// the sender's keyframes before it at that tick, so the numbers of a sender never repeat and a
/// restarted keeper's, numbered from the tick, do not collide with its predecessor's
/// (docs/ARCHITECTURE.md "Keyframes").
inline constexpr int kKeyframesPerTick = 256;
inline std::int64_t keyframeNumber(std::int64_t tick, int nthAtTick) {
  return tick * kKeyframesPerTick + nthAtTick;
}

/// Gathers the tiles of one keyframe (map_tile_t) into a whole map: Λ over the grid, the tick
/// and time, the smallest applied_tick of each agent over the tiles, and the poses. A tile of
/// another keyframe, or of another sender, starts a new one; a keyframe counts only if each of
/// its tiles was published at or after `notBeforeUtime`.
class KeyframeAssembly {
 public:
  explicit KeyframeAssembly(const Domain& domain) : domain_(domain) {}

  /// Adds a validated tile (isValid: inside the grid). @return true when it completes a
  /// keyframe whose every tile is newer than `notBeforeUtime`: then the accessors hold it.
  bool add(const map_tile_t& msg, std::int64_t notBeforeUtime);
  /// Forgets the keyframe being gathered.
  void reset() { number_ = -1; }

  std::int64_t number() const { return number_; }
  const std::string& sender() const { return sender_; }
  std::int64_t tick() const { return tick_; }
  double time() const { return time_; }
  const std::vector<double>& values() const { return values_; }  //!< Λ, Domain::linearIndex
  const std::vector<std::int64_t>& applied() const { return applied_; }
  const std::vector<pose_t>& poses() const { return poses_; }

 private:
  const Domain& domain_;
  std::int64_t number_{-1};
  std::string sender_;
  std::int64_t tick_{0};
  double time_{0.0};
  int seen_{0};
  bool usable_{false};
  std::vector<double> values_;
  std::vector<std::int64_t> applied_;
  std::vector<pose_t> poses_;
  std::vector<bool> have_;
};

}  // namespace cov::net
