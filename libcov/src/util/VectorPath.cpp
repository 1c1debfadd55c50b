#include <cov/util/VectorPath.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "util/Lanes.h"

namespace cov {

namespace {
bool cpuHasAvx2() {
#if COV_HAVE_AVX2_PATH
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

VectorPath initialPath() {
  const char* env = std::getenv("COV_VECTOR_PATH");
  if (env != nullptr && std::strcmp(env, "baseline") == 0) return VectorPath::baseline;
  return cpuHasAvx2() ? VectorPath::avx2 : VectorPath::baseline;
}

VectorPath& activePath() {
  static VectorPath path = initialPath();
  return path;
}
}  // namespace

namespace lanes {
bool useAvx2() { return activePath() == VectorPath::avx2; }
}  // namespace lanes

VectorPath vectorPath() { return activePath(); }

const char* vectorPathName(VectorPath path) {
  return path == VectorPath::avx2 ? "avx2" : "baseline";
}

void setVectorPath(VectorPath path) {
  if (path == VectorPath::avx2 && !cpuHasAvx2())
    throw std::invalid_argument("setVectorPath(): this CPU has no AVX2 and FMA");
  activePath() = path;
}

}  // namespace cov
