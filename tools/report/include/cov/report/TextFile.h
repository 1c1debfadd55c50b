#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace cov::report {

/// printf's "%.<precision>g" of `v` into [first, last) (at least 32 characters), returning
/// the end: std::to_chars with that precision (the C++ standard defines it as printf), but
/// for 10^-4 <= |v| < 10^precision (precision <= 15) written from the integer of its
/// rounded digits whenever that rounding is certain, which takes half the time.
char* formatGeneral(char* first, char* last, double v, int precision);

/// A text file written through one fixed buffer: numbers are formatted straight into it (no
/// locale, no format string to parse, no allocation per line) and the buffer goes to the
/// file whenever it is nearly full. `number(v, p)` writes exactly the bytes of printf's
/// "%.<p>g" (formatGeneral), which is also what an ostream with setprecision(p) writes.
class TextFile {
 public:
  /// @throw std::runtime_error when the file cannot be opened for writing.
  explicit TextFile(const std::string& path);
  ~TextFile();  // writes what is left; a failure there is lost, close() reports it
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  TextFile& number(double v, int precision) {
    reserve(kLongestNumber);
    pos_ = formatGeneral(pos_, end_, v, precision);
    return *this;
  }
  TextFile& integer(std::int64_t v) {
    reserve(kLongestNumber);
    pos_ = std::to_chars(pos_, end_, v).ptr;
    return *this;
  }
  TextFile& text(std::string_view s);
  TextFile& put(char c) {
    reserve(1);
    *pos_++ = c;
    return *this;
  }

  /// Writes the rest and closes the file. @throw std::runtime_error when a write failed.
  void close();

 private:
  // "%.17g" of a double is at most 24 characters ("-2.2250738585072014e-308"); any
  // precision up to 17 fits, and so does any 64-bit integer.
  static constexpr std::size_t kLongestNumber = 32;
  void reserve(std::size_t n) {
    if (static_cast<std::size_t>(end_ - pos_) < n) flush();
  }
  void flush();

  std::string path_;
  std::FILE* file_{nullptr};
  bool failed_{false};
  char buf_[1 << 16];
  char* pos_{buf_};
  char* const end_{buf_ + sizeof buf_};
};

}  // namespace cov::report
