#pragma once

#include <chrono>
#include <cstdint>

namespace cov::net {

/// Wall-clock time for `utime` fields [µs since the Unix epoch].
inline std::int64_t nowUtime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// A monotonic clock for deadlines and rates [s].
inline double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace cov::net
