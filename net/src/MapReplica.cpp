#include <cov/net/MapReplica.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace cov::net {

MapReplica::MapReplica(std::shared_ptr<const Domain> domain, double A, double B, double dt,
                       int agents, Mode mode)
    : map_(std::move(domain), A, B),
      dt_(dt),
      agents_(agents),
      mode_(mode),
      applied_(static_cast<std::size_t>(agents), -1),
      kf_(map_.domain()) {}

void MapReplica::startEmpty() {
  if (synced()) return;
  tick_ = 0;
  // Deltas that came before the first tick are of this mission's step 0 at the earliest.
}

void MapReplica::addDeposit(int agent, std::int64_t tick, const CoveragePatch& patch) {
  if (synced() && tick < tick_) {  // its step is already in the map
    if (mode_ == Mode::kLockstep) {
      ++lateDiscarded_;
      return;
    }
    if (tick <= applied_[static_cast<std::size_t>(agent)]) return;  // a duplicate
    ++lateApplied_;
    apply(agent, tick, patch);
    return;
  }
  pending_[tick][agent] = patch;
}

void MapReplica::addDelta(const coverage_delta_t& msg) {
  CoveragePatch p;
  fromMessage(msg, p);
  addDeposit(msg.agent, msg.tick, p);
}

void MapReplica::apply(int agent, std::int64_t tick, const CoveragePatch& p) {
  map_.applyPatch(p);
  auto& a = applied_[static_cast<std::size_t>(agent)];
  a = std::max(a, tick);
}

void MapReplica::stepDecay() {
  // t_k = k·dt exactly, as cov-sim and Mission count the steps (not a sum of dt's).
  map_.advanceTo(static_cast<double>(tick_ + 1) * dt_);
  ++tick_;
}

bool MapReplica::advanceTo(const tick_t& m, bool force) {
  if (!synced()) return false;
  if (m.tick <= tick_) return m.tick == tick_;
  if (mode_ == Mode::kLockstep && m.tick == tick_ + 1) {
    // The deposits of step tick_ of every contributor, applied in increasing agent id after
    // the decay: the floating-point operations of Mission::step, in its order.
    auto it = pending_.find(tick_);
    int absent = 0;
    for (int c : m.contributors)
      if (it == pending_.end() || it->second.count(c) == 0) ++absent;
    if (absent > 0 && !force) return false;
    missing_ += absent;
    loss_ = loss_ || absent > 0;
    const std::int64_t step = tick_;
    stepDecay();
    if (it != pending_.end()) {
      for (int c : m.contributors) {
        auto jt = it->second.find(c);
        if (jt != it->second.end()) apply(c, step, jt->second);
      }
    }
    pending_.erase(pending_.begin(), pending_.upper_bound(step));
    return true;
  }
  // Realtime (or a lockstep tick missed on the bus): decay to the tick, add what is due.
  if (mode_ == Mode::kLockstep) loss_ = true;  // the missed ticks' contributors are unknown
  while (tick_ < m.tick) stepDecay();
  applyDue();
  return true;
}

void MapReplica::applyDue() {
  if (!synced()) return;
  // A deposit of step j is part of Λ from t_{j+1}: due once the map is at tick j + 1.
  auto end = pending_.lower_bound(tick_);
  for (auto it = pending_.begin(); it != end; ++it)
    for (const auto& [agent, p] : it->second) apply(agent, it->first, p);
  pending_.erase(pending_.begin(), end);
}

void MapReplica::desync() {
  tick_ = -1;
  kf_.reset();
}

bool MapReplica::addTile(const map_tile_t& msg, std::int64_t notBeforeUtime) {
  if (synced() || !kf_.add(msg, notBeforeUtime)) return false;
  map_.setValues(kf_.values(), kf_.time());
  tick_ = kf_.tick();
  applied_ = kf_.applied();
  // Keep only the deposits the keyframe does not hold.
  for (auto it = pending_.begin(); it != pending_.end();) {
    auto& byAgent = it->second;
    for (auto jt = byAgent.begin(); jt != byAgent.end();) {
      if (it->first <= applied_[static_cast<std::size_t>(jt->first)])
        jt = byAgent.erase(jt);
      else
        ++jt;
    }
    it = byAgent.empty() ? pending_.erase(it) : std::next(it);
  }
  if (mode_ == Mode::kRealtime) applyDue();
  return true;
}

std::vector<map_tile_t> MapReplica::keyframe(std::int64_t number, int tileSize,
                                             const std::vector<pose_t>& poses) const {
  const Domain& d = map_.domain();
  std::vector<map_tile_t> tiles;
  const int nx = (d.sizeX() + tileSize - 1) / tileSize, ny = (d.sizeY() + tileSize - 1) / tileSize;
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx) {
      map_tile_t t;
      t.keyframe = number;
      t.tick = tick_;
      t.t = map_.time();
      t.tile_index = static_cast<std::int32_t>(tiles.size());
      t.tile_count = nx * ny;
      t.cx0 = tx * tileSize;
      t.cy0 = ty * tileSize;
      t.width = std::min(tileSize, d.sizeX() - t.cx0);
      t.height = std::min(tileSize, d.sizeY() - t.cy0);
      t.n = t.width * t.height;
      t.values.resize(static_cast<std::size_t>(t.n));
      for (int r = 0; r < t.height; ++r)
        for (int c = 0; c < t.width; ++c)
          t.values[static_cast<std::size_t>(r * t.width + c)] = map_.value(t.cx0 + c, t.cy0 + r);
      t.n_agents = agents_;
      t.applied_tick = applied_;
      t.poses = poses;
      tiles.push_back(std::move(t));
    }
  return tiles;
}

void writeMapFile(const std::string& path, const CoverageMap& map) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("writeMapFile(): cannot write '" + path + "'");
  const Domain& d = map.domain();
  std::fprintf(f, "%d %d %.17g\n", d.sizeX(), d.sizeY(), map.time());
  for (std::size_t i = 0; i < d.cellCount(); ++i) std::fprintf(f, "%.17g\n", map.value(i));
  if (std::fclose(f) != 0) throw std::runtime_error("writeMapFile(): error writing '" + path + "'");
}

}  // namespace cov::net
