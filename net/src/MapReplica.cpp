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
      window_(repairWindowSteps(dt)),
      held_(static_cast<std::size_t>(agents) * window_),
      newest_(static_cast<std::size_t>(agents), -1),
      base_(static_cast<std::size_t>(agents), -1),
      applied_(static_cast<std::size_t>(agents), -1),
      kf_(map_.domain()) {}

void MapReplica::startEmpty() {
  if (synced()) return;
  tick_ = 0;
  // Deltas that came before the first tick are of this mission's step 0 at the earliest.
}

MapReplica::Held* MapReplica::admit(int agent, std::int64_t step) {
  const auto a = static_cast<std::size_t>(agent);
  Held& h = slot(agent, step);
  const bool wasMissing = h.step == step && h.state == Held::kMissing;
  if (h.step == step && !wasMissing) {  // a copy of one held or applied
    ++duplicates_;
    return nullptr;
  }
  // Older than the ring reaches (its slot may have held it), in the keyframe the map was
  // built from, or (lockstep) a step already in the map: not part of it.
  if (step <= newest_[a] - static_cast<std::int64_t>(window_) || step <= base_[a] ||
      (mode_ == Mode::kLockstep && synced() && step < tick_)) {
    ++lateDiscarded_;
    return nullptr;
  }
  if (wasMissing) {
    --missingCount_;
    ++repaired_;
  } else if (h.state == Held::kPending || h.state == Held::kMissing) {
    // The slot's older step never came to be applied: lost to this copy of the map (unsynced,
    // the keyframe it waits for is newer, and holds it).
    if (h.state == Held::kPending) --pendingCount_;
    if (h.state == Held::kMissing) --missingCount_;
    if (synced()) {
      ++missing_;
      loss_ = true;
    }
  }
  h.step = step;
  h.state = Held::kEmpty;
  newest_[a] = std::max(newest_[a], step);
  return &h;
}

void MapReplica::place(int agent, Held& h) {
  if (synced() && h.step < tick_) {  // realtime, its step already in the map: aged
    ++lateApplied_;
    applyHeld(agent, h);
    return;
  }
  h.state = Held::kPending;
  ++pendingCount_;
}

void MapReplica::addDeposit(int agent, std::int64_t tick, const CoveragePatch& patch) {
  Held* h = admit(agent, tick);
  if (!h) return;
  h->patch = patch;  // copy-assign: keeps the slot's capacity
  place(agent, *h);
}

bool MapReplica::addDelta(const coverage_delta_t& msg, double now) {
  const bool marked =
      mode_ == Mode::kRealtime && msg.prev_tick >= 0 && expect(msg.agent, msg.prev_tick, now);
  Held* h = admit(msg.agent, msg.tick);
  if (!h) return marked;
  fromMessage(msg, h->patch);
  place(msg.agent, *h);
  return marked;
}

bool MapReplica::expect(int agent, std::int64_t step, double now) {
  const auto a = static_cast<std::size_t>(agent);
  if (!synced() || step < 0 || step <= base_[a]) return false;  // a keyframe will hold it
  Held& h = slot(agent, step);
  if (h.step == step) return false;  // held, applied, or already missing
  if (step <= newest_[a] - static_cast<std::int64_t>(window_) || h.state == Held::kPending ||
      h.state == Held::kMissing) {
    // Beyond the ring, or its slot still taken by an older step: it cannot be waited for.
    ++missing_;
    loss_ = true;
    return false;
  }
  h.step = step;
  h.state = Held::kMissing;
  h.since = now;
  ++missingCount_;
  return true;
}

void MapReplica::giveUpAll() {
  for (std::size_t i = 0; i < held_.size() && missingCount_ > 0; ++i)
    if (held_[i].state == Held::kMissing) giveUp(static_cast<int>(i / window_), held_[i].step);
}

void MapReplica::giveUp(int agent, std::int64_t step) {
  Held& h = slot(agent, step);
  if (h.step != step || h.state != Held::kMissing) return;
  h.state = Held::kEmpty;
  h.step = -1;  // should it come after all, it is taken (aged) like any late delta
  --missingCount_;
  ++missing_;
  loss_ = true;
}

void MapReplica::apply(int agent, std::int64_t tick, const CoveragePatch& p) {
  map_.applyPatch(p);
  auto& a = applied_[static_cast<std::size_t>(agent)];
  a = std::max(a, tick);
}

void MapReplica::applyHeld(int agent, Held& h) {
  apply(agent, h.step, h.patch);
  h.state = Held::kDone;
}

void MapReplica::dropPending(std::int64_t step) {
  // Nothing older than `step` is pending (each lockstep advance and each keyframe settles
  // what is before the map's tick): one slot per agent.
  for (int a = 0; a < agents_ && pendingCount_ > 0; ++a) {
    Held& h = slot(a, step);
    if (h.state == Held::kPending && h.step == step) {
      h.state = Held::kDone;  // a copy that comes later is a duplicate
      --pendingCount_;
    }
  }
}

void MapReplica::applyDueSince(std::int64_t from) {
  // Pending deposits are of the map's tick or later when it moves (older ones were applied
  // on arrival): those of steps [from, tick_) are now due, agents × (tick_ - from) slots.
  const auto steps = static_cast<std::int64_t>(window_);
  for (int a = 0; a < agents_ && pendingCount_ > 0; ++a)
    for (std::int64_t k = std::max(from, tick_ - steps); k < tick_; ++k) {
      Held& h = slot(a, k);
      if (h.state == Held::kPending && h.step < tick_) {
        --pendingCount_;
        applyHeld(a, h);
      }
    }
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
    const std::int64_t step = tick_;
    int absent = 0;
    for (int c : m.contributors) {
      const Held& h = slot(c, step);
      if (h.step != step || h.state != Held::kPending) ++absent;
    }
    if (absent > 0 && !force) return false;
    missing_ += absent;
    loss_ = loss_ || absent > 0;
    stepDecay();
    for (int c : m.contributors) {
      Held& h = slot(c, step);
      if (h.step == step && h.state == Held::kPending) {
        --pendingCount_;
        applyHeld(c, h);
      }
    }
    dropPending(step);  // the non-contributors' deposits are not in the truth
    return true;
  }
  // Realtime (or a lockstep tick missed on the bus): decay to the tick, add what is due.
  if (mode_ == Mode::kLockstep) loss_ = true;  // the missed ticks' contributors are unknown
  const std::int64_t from = tick_;
  while (tick_ < m.tick) stepDecay();
  applyDueSince(from);
  return true;
}

std::size_t MapReplica::missingContributors(const tick_t& m, std::vector<int>& out) const {
  out.clear();
  if (!synced() || m.tick != tick_ + 1) return 0;
  for (int c : m.contributors) {
    const Held& h = slot(c, tick_);
    if (h.step != tick_ || h.state != Held::kPending) out.push_back(c);
  }
  return out.size();
}

void MapReplica::applyDue() {
  if (!synced()) return;
  // A deposit of step j is part of Λ from t_{j+1}: due once the map is at tick j + 1.
  // agents × window slots visited, only while deposits are pending.
  for (std::size_t i = 0; i < held_.size() && pendingCount_ > 0; ++i) {
    Held& h = held_[i];
    if (h.state == Held::kPending && h.step < tick_) {
      --pendingCount_;
      applyHeld(static_cast<int>(i / window_), h);
    }
  }
}

void MapReplica::desync() {
  tick_ = -1;
  kf_.reset();
  // The keyframe it rebuilds from holds whatever was missing.
  for (Held& h : held_)
    if (h.state == Held::kMissing) {
      h.state = Held::kEmpty;
      h.step = -1;
    }
  missingCount_ = 0;
}

bool MapReplica::addTile(const map_tile_t& msg, std::int64_t notBeforeUtime) {
  if (synced() || !kf_.add(msg, notBeforeUtime)) return false;
  map_.setValues(kf_.values(), kf_.time());
  tick_ = kf_.tick();
  applied_ = kf_.applied();
  base_ = kf_.applied();
  // Keep only the deposits the keyframe does not hold; of those before its tick, realtime
  // applies them (aged), lockstep drops them (not a contributor's: the keyframe would hold
  // it). Nothing older than the map's tick stays pending. agents × window slots, once.
  for (std::size_t i = 0; i < held_.size(); ++i) {
    Held& h = held_[i];
    if (h.state != Held::kPending) continue;
    if (h.step <= base_[i / window_] || (mode_ == Mode::kLockstep && h.step < tick_)) {
      h.state = Held::kDone;
      --pendingCount_;
    }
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
