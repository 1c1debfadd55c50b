// Numbers as text, where the text stands for the number: scenario values and dumps, power
// settings' names.
#pragma once

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace cov {

/// The shortest text that reads back to the same double (std::to_chars: "500", "333.3333",
/// "1000001", "1e+06", "0.1"): a number written this way and read by numberFromText() is the
/// same number, bit for bit.
std::string shortestText(double value);

/// `text` without one leading '+' (which std::from_chars refuses and a person may well write).
inline std::string_view withoutPlus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

/// The finite number that the whole of `text` spells (a leading '+' allowed), or nothing.
std::optional<double> numberFromText(std::string_view text);

/// The integer that the whole of `text` spells (a leading '+' allowed), or nothing (also when
/// it does not fit in Int).
template <class Int>
std::optional<Int> integerFromText(std::string_view text) {
  text = withoutPlus(text);
  Int v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

}  // namespace cov
