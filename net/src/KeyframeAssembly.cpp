#include <cov/net/KeyframeAssembly.h>

#include <algorithm>

namespace cov::net {

bool KeyframeAssembly::add(const map_tile_t& msg, std::int64_t notBeforeUtime) {
  if (msg.keyframe != number_ || msg.sender != sender_) {
    number_ = msg.keyframe;
    sender_ = msg.sender;
    tick_ = msg.tick;
    time_ = msg.t;
    seen_ = 0;
    usable_ = msg.utime >= notBeforeUtime;
    values_.assign(domain_.cellCount(), 0.0);
    have_.assign(static_cast<std::size_t>(msg.tile_count), false);
    applied_ = msg.applied_tick;
    poses_ = msg.poses;
  }
  if (msg.tick != tick_ || static_cast<std::size_t>(msg.tile_count) != have_.size()) return false;
  if (msg.utime < notBeforeUtime) usable_ = false;
  const auto idx = static_cast<std::size_t>(msg.tile_index);
  if (have_[idx]) return false;
  have_[idx] = true;
  ++seen_;
  for (int r = 0; r < msg.height; ++r)
    for (int c = 0; c < msg.width; ++c)
      values_[domain_.linearIndex(msg.cx0 + c, msg.cy0 + r)] =
          msg.values[static_cast<std::size_t>(r) * static_cast<std::size_t>(msg.width) +
                     static_cast<std::size_t>(c)];
  for (std::size_t a = 0; a < applied_.size(); ++a)
    applied_[a] = std::min(applied_[a], msg.applied_tick[a]);
  return seen_ == msg.tile_count && usable_;
}

}  // namespace cov::net
