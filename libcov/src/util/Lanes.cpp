#include "util/Lanes.h"

namespace cov::lanes {

namespace {
template <class V>
COV_LANES_INLINE void scaleLanes(double* p, std::size_t n, double factor) {
  constexpr auto W = static_cast<std::size_t>(width<V>);
  std::size_t i = 0;
  for (; i + W <= n; i += W) store(p + i, load<V>(p + i) * factor);
  for (; i < n; ++i) p[i] *= factor;
}
#if COV_HAVE_AVX2_PATH
COV_AVX2_TARGET void scaleAvx2(double* p, std::size_t n, double factor) {
  scaleLanes<V4>(p, n, factor);
}
#endif
}  // namespace

void scale(double* p, std::size_t n, double factor) {
#if COV_HAVE_AVX2_PATH
  if (useAvx2()) return scaleAvx2(p, n, factor);
#endif
  scaleLanes<V2>(p, n, factor);
}

}  // namespace cov::lanes
