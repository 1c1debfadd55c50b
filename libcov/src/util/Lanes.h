// Groups of cells in vector registers, for libcov's per-step loops (footprint, deposit).
#pragma once

#include <Eigen/Core>

namespace cov::lanes {

/// Cells per group. Eigen maps a fixed-size array of two doubles onto one vector register
/// (SSE2 on baseline x86-64, NEON on aarch64), so a loop over groups is vector code whatever
/// the auto-vectoriser makes of it. Two lanes, not four: the footprint loop keeps eight sums,
/// and eight four-lane sums would not fit SSE2's sixteen registers.
constexpr int kLanes = 2;
using Lanes = Eigen::Array<double, kLanes, 1>;

/// kLanes values from p (no alignment needed), and their store.
EIGEN_ALWAYS_INLINE Lanes load(const double* p) { return Eigen::Map<const Lanes>(p); }
EIGEN_ALWAYS_INLINE void store(double* p, const Lanes& v) { Eigen::Map<Lanes>{p} = v; }

/// Fewer than kLanes values from p, the rest padded with `pad`: the last group of a row.
inline Lanes loadPartial(const double* p, int count, double pad = 0.0) {
  Lanes v = Lanes::Constant(pad);
  for (int j = 0; j < count; ++j) v[j] = p[j];
  return v;
}
inline void storePartial(double* p, const Lanes& v, int count) {
  for (int j = 0; j < count; ++j) p[j] = v[j];
}

}  // namespace cov::lanes
