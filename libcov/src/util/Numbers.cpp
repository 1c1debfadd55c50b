#include <cov/util/Numbers.h>

#include <array>
#include <cmath>

namespace cov {

std::string shortestText(double value) {
  std::array<char, 32> buf{};  // the longest shortest form of a double has 24 characters
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), res.ptr);
}

std::optional<double> numberFromText(std::string_view text) {
  text = withoutPlus(text);
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace cov
