// Groups of cells in vector registers, for libcov's per-step loops (footprint, deposit) and
// Algorithm 1's passes over the grid (objectives/BlobGridScan.cpp, and the 4-cell searches of
// BlobDrops.cpp and BlobLabelling.cpp; baseline lanes only).
//
// A loop body is written once, as a template over a vector type V of `width<V>` doubles
// (GCC/Clang vector extensions: arithmetic, comparisons and `?:` act lane by lane, and no
// function is emitted for them), and instantiated twice:
//   - V2 (two lanes) in a function of the baseline target: SSE2 on x86-64, NEON on aarch64;
//   - V4 (four lanes) in a function marked COV_AVX2_TARGET, on x86-64 only, called when the
//     CPU has AVX2 and FMA (useAvx2()).
// The target attribute applies to that function and to what is inlined into it, so the
// helpers below are always inlined and nothing compiled for AVX2 can be reached from the
// baseline path (libcov builds with -Wno-psabi: GCC's note on passing four-lane vectors
// outside an AVX function does not apply to functions that are always inlined, and every
// function that handles them must be). Two lanes, not four, on the baseline: the footprint
// loop keeps eight sums, and eight four-lane sums would not fit SSE2's sixteen registers
// (AVX2 has sixteen of twice the width).
#pragma once

#include <cstddef>
#include <cstring>

#if defined(__GNUC__) && defined(__x86_64__)
#define COV_HAVE_AVX2_PATH 1
#define COV_AVX2_TARGET __attribute__((target("avx2,fma")))
#else
#define COV_HAVE_AVX2_PATH 0
#define COV_AVX2_TARGET
#endif

#define COV_LANES_INLINE inline __attribute__((always_inline))
// The same for a lambda, written after its parameter list.
#define COV_LANES_INLINE_LAMBDA __attribute__((always_inline))

namespace cov::lanes {

using V2 = double __attribute__((vector_size(16)));
using V4 = double __attribute__((vector_size(32)));

template <class V>
inline constexpr int width = static_cast<int>(sizeof(V) / sizeof(double));

/// Whether the four-lane path is in use (cov::vectorPath(), VectorPath.h).
bool useAvx2();

/// p[i] *= factor for i < n, on the path in use.
void scale(double* p, std::size_t n, double factor);

template <class V>
COV_LANES_INLINE V splat(double x) {
  return V{} + x;
}
/// 0, 1, …, width − 1.
template <class V>
COV_LANES_INLINE V iota() {
  V v{};
  for (int j = 0; j < width<V>; ++j) v[j] = j;
  return v;
}
template <class V>
COV_LANES_INLINE V max(V a, V b) {
  return a > b ? a : b;
}
template <class V>
COV_LANES_INLINE V min(V a, V b) {
  return a < b ? a : b;
}
template <class V>
COV_LANES_INLINE double sum(V v) {
  double s = 0.0;
  for (int j = 0; j < width<V>; ++j) s += v[j];
  return s;
}

/// 1 in the last `count` lanes, 0 in the others: the weight of a row's last group when it
/// is laid over the end of the row and its first lanes were already done.
template <class V>
COV_LANES_INLINE V lastLanes(int count) {
  return iota<V>() >= static_cast<double>(width<V> - count) ? splat<V>(1.0) : V{};
}
/// a where weight > 0, b elsewhere.
template <class V>
COV_LANES_INLINE V select(V weight, V a, V b) {
  return weight > V{} ? a : b;
}

/// width<V> values from p (no alignment needed), and their store.
template <class V, class T>
COV_LANES_INLINE V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
COV_LANES_INLINE void store(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

/// The first `count` (≤ width<V>) values from p, the other lanes set to `pad`, and their
/// store: a row's last group when the row is narrower than a group. With count = width<V>
/// known where they are inlined they are load() and store().
template <class V>
COV_LANES_INLINE V loadFirst(const double* p, int count, double pad = 0.0) {
  if (count == width<V>) return load<V>(p);
  V v = splat<V>(pad);
  for (int j = 0; j < count; ++j) v[j] = p[j];
  return v;
}
template <class V>
COV_LANES_INLINE void storeFirst(double* p, V v, int count) {
  if (count == width<V>) return store(p, v);
  for (int j = 0; j < count; ++j) p[j] = v[j];
}

/// Integer lanes for comparison masks (all ones where true, 0 where false): M2 is what a V2
/// comparison gives, I4 what an I4 comparison gives. Masks are narrowed lane by lane, the
/// first argument's lanes first, to bytes that can be stored as flags (`bytes`) or to bits
/// (`bits`). Each narrowing takes the masks of one comparison: GCC turns an `&` of two V2
/// comparisons into a boolean vector that it narrows one lane at a time.
///
/// The vector extensions lack two operations these need, a saturating narrowing and the sign
/// bits of the lanes; x86-64 has each as one instruction (packssdw and packsswb, movmskps),
/// against a dozen for the generic forms below them, which give the same results on masks.
using M2 = decltype(V2{} > V2{});
using I4 = int __attribute__((vector_size(16)));
using I8 = short __attribute__((vector_size(16)));
using I16 = signed char __attribute__((vector_size(16)));

/// The masks of two V2 comparisons as one I4, a's lanes first.
COV_LANES_INLINE I4 narrow(M2 a, M2 b) {
  return __builtin_shufflevector(reinterpret_cast<I4>(a), reinterpret_cast<I4>(b), 0, 2, 4, 6);
}
/// Four I4 masks as 16 bytes, a's lanes first.
COV_LANES_INLINE I16 bytes(I4 a, I4 b, I4 c, I4 d) {
#if defined(__GNUC__) && defined(__x86_64__)
  return reinterpret_cast<I16>(__builtin_ia32_packsswb128(__builtin_ia32_packssdw128(a, b),
                                                          __builtin_ia32_packssdw128(c, d)));
#else
  const auto halve = [](I4 x, I4 y) COV_LANES_INLINE_LAMBDA {
    return __builtin_shufflevector(reinterpret_cast<I8>(x), reinterpret_cast<I8>(y), 0, 2, 4, 6, 8,
                                   10, 12, 14);
  };
  return __builtin_shufflevector(reinterpret_cast<I16>(halve(a, b)),
                                 reinterpret_cast<I16>(halve(c, d)), 0, 2, 4, 6, 8, 10, 12, 14, 16,
                                 18, 20, 22, 24, 26, 28, 30);
#endif
}
/// Bit k set when lane k of the mask is.
COV_LANES_INLINE unsigned bits(I4 mask) {
#if defined(__GNUC__) && defined(__x86_64__)
  using F4 = float __attribute__((vector_size(16)));
  return static_cast<unsigned>(__builtin_ia32_movmskps(reinterpret_cast<F4>(mask)));
#else
  const I4 w = mask & I4{1, 2, 4, 8};
  return static_cast<unsigned>(w[0] | w[1] | w[2] | w[3]);
#endif
}

}  // namespace cov::lanes
