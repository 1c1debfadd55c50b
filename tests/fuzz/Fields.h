// The fields of each message, by name, for the fuzz mutator's typed edits (Mutator.h): a
// visitor sees every numeric and string field of a decoded message, and its array counts
// apart. Layouts are never written here: bytes come from the messages' own encode(), and
// the arrays that follow a count from net::fitArrays.
#pragma once

#include <cov/net/Messages.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cov::fuzz {

// A visitor has operator() for std::int64_t&, std::int32_t&, std::int8_t&, double& and
// std::string&, and count(std::int32_t&) for an array count.
template <class V, class T>
void each(V& v, std::vector<T>& values) {
  for (T& x : values) v(x);
}

template <class V, class Msg>
void header(V& v, Msg& m) {
  v(m.utime);
  v(m.mission);
  v(m.sender);
  v(m.seq);
  v(m.boot);
}

template <class V>
void visitPose(pose_t& p, V& v) {
  header(v, p);
  v(p.agent);
  v(p.tick);
  v(p.t);
  v(p.x);
  v(p.y);
  v(p.vx);
  v(p.vy);
  v(p.theta);
  v(p.path_length);
  v(p.present);
}

template <class V>
void visitFields(tick_t& m, V& v) {
  header(v, m);
  v(m.tick);
  v(m.t);
  v(m.total_ticks);
  v.count(m.n_agents);
  for (pose_t& p : m.poses) visitPose(p, v);
  v.count(m.n_contributors);
  each(v, m.contributors);
}

template <class V>
void visitFields(command_t& m, V& v) {
  header(v, m);
  v(m.agent);
  v(m.tick);
  v(m.t);
  v(m.ux);
  v(m.uy);
  v(m.v);
  v(m.omega);
  v(m.power);
  v(m.varsigma);
  v(m.w_loc);
  v(m.w_glo);
  v(m.objective_id);
  v(m.has_objective);
  v(m.objective_x);
  v(m.objective_y);
  v(m.tick_utime);
  v(m.avoiding);
}

template <class V>
void visitFields(coverage_delta_t& m, V& v) {
  header(v, m);
  v(m.agent);
  v(m.tick);
  v(m.prev_tick);
  v(m.stamp);
  v(m.cx0);
  v(m.cy0);
  v(m.width);
  v(m.height);
  v.count(m.n);
  each(v, m.increments);
}

template <class V>
void visitFields(objectives_t& m, V& v) {
  header(v, m);
  v(m.tick);
  v(m.t);
  v.count(m.n_agents);
  each(v, m.objective_id);
  each(v, m.has_point);
  each(v, m.point_x);
  each(v, m.point_y);
  v.count(m.n_blobs);
  each(v, m.blob_id);
  each(v, m.blob_x);
  each(v, m.blob_y);
  each(v, m.blob_cells);
  each(v, m.blob_error);
  each(v, m.blob_born);
}

template <class V>
void visitFields(map_tile_t& m, V& v) {
  header(v, m);
  v(m.keyframe);
  v(m.tick);
  v(m.t);
  v(m.tile_index);
  v(m.tile_count);
  v(m.cx0);
  v(m.cy0);
  v(m.width);
  v(m.height);
  v.count(m.n);
  each(v, m.values);
  v.count(m.n_agents);
  each(v, m.applied_tick);
  for (pose_t& p : m.poses) visitPose(p, v);
}

template <class V>
void visitFields(metrics_t& m, V& v) {
  header(v, m);
  v(m.tick);
  v(m.total_ticks);
  v(m.t);
  v(m.error);
  v(m.rms_error);
  v(m.mean_error);
  v(m.mean_power);
  v(m.objectives);
  v(m.has_distribution);
  v(m.lambda_min);
  v(m.lambda_q1);
  v(m.lambda_median);
  v(m.lambda_q3);
  v(m.lambda_max);
  v(m.lambda_mean);
  v(m.power);
  v(m.seed);
  v(m.min_separation);
  v(m.avoidance_active);
  v(m.obstacle_incursions);
  v.count(m.n_agents);
  each(v, m.path_length);
  each(v, m.present);
}

template <class V>
void visitFields(status_t& m, V& v) {
  header(v, m);
  v(m.process);
  v(m.agent);
  v(m.state);
  v(m.tick);
  v(m.last_delta);
  v(m.received);
  v(m.dropped);
  v(m.rejected);
  v(m.rejected_unsigned);
  v(m.rejected_forged);
  v(m.rejected_replayed);
}

template <class V>
void visitFields(repair_t& m, V& v) {
  header(v, m);
  v(m.kind);
  v(m.agent);
  v.count(m.n);
  each(v, m.ticks);
}

/// The bytes of an encoding that a visitor sees: LCM's sizes of each field (a string is its
/// length, its bytes and a NUL); with the 8 bytes of the fingerprint, a message whose every
/// field is visited gives its getEncodedSize().
struct EncodedBytes {
  std::size_t bytes{0};
  void operator()(std::int64_t&) { bytes += 8; }
  void operator()(double&) { bytes += 8; }
  void operator()(std::int32_t&) { bytes += 4; }
  void operator()(std::int8_t&) { bytes += 1; }
  void operator()(std::string& s) { bytes += 4 + s.size() + 1; }
  void count(std::int32_t&) { bytes += 4; }
};

template <class Msg>
std::size_t visitedBytes(Msg m) {
  EncodedBytes b;
  visitFields(m, b);
  return 8 + b.bytes;
}

}  // namespace cov::fuzz
