#include <cov/report/TextFile.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace cov::report {

char* formatGeneral(char* first, char* last, double v, int precision) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};  // exact
  const int p = precision;
  const double a = std::fabs(v);
  if (p >= 1 && p <= 15 && a >= 1e-4 && a < kPow10[p]) {
    // The decimal exponent, 10^e <= a < 10^(e + 1) but within an ulp of a power of ten
    // (where s below lands at an end of its range and the slow path takes over).
    int e = p - 1;
    while (e > -4 && a < (e >= 0 ? kPow10[e] : 1.0 / kPow10[-e])) --e;
    // a·10^(p−1−e), one rounding of the exact product (the power is exact): its integer
    // part and fraction are those of the exact value unless the fraction lies within the
    // rounding's error (≤ s·2^-53) of 0, 1/2 or 1, and then to_chars decides.
    const double s = a * kPow10[p - 1 - e];
    const double whole = std::floor(s), f = s - whole, margin = s * 0x1p-50;
    if (s > kPow10[p - 1] + 1.0 && s < kPow10[p] - 1.0 && f > margin && f < 1.0 - margin &&
        std::fabs(f - 0.5) > margin) {
      // The p digits of the rounded value; %g then drops the fraction's trailing zeros.
      auto r = static_cast<std::uint64_t>(whole) + (f > 0.5 ? 1 : 0);
      char digits[16];
      for (int k = p - 1; k >= 0; --k, r /= 10) digits[k] = static_cast<char>('0' + r % 10);
      const int intDigits = e + 1;  // before the point; <= 0: "0." and -intDigits zeros
      int n = p;
      while (n > std::max(intDigits, 0) && digits[n - 1] == '0') --n;
      char* o = first;
      if (v < 0) *o++ = '-';
      if (intDigits <= 0) {
        *o++ = '0';
        *o++ = '.';
        for (int k = 0; k < -intDigits; ++k) *o++ = '0';
        for (int k = 0; k < n; ++k) *o++ = digits[k];
      } else {
        for (int k = 0; k < intDigits; ++k) *o++ = digits[k];
        if (n > intDigits) *o++ = '.';
        for (int k = intDigits; k < n; ++k) *o++ = digits[k];
      }
      return o;
    }
  }
  return std::to_chars(first, last, v, std::chars_format::general, precision).ptr;
}

TextFile::TextFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  std::setvbuf(file_, nullptr, _IONBF, 0);  // buf_ is the buffer: one write(2) per flush
}

TextFile::~TextFile() {
  if (!file_) return;
  flush();
  std::fclose(file_);
}

TextFile& TextFile::text(std::string_view s) {
  while (!s.empty()) {
    if (pos_ == end_) flush();
    const std::size_t n = std::min(s.size(), static_cast<std::size_t>(end_ - pos_));
    std::memcpy(pos_, s.data(), n);
    pos_ += n;
    s.remove_prefix(n);
  }
  return *this;
}

void TextFile::flush() {
  const auto n = static_cast<std::size_t>(pos_ - buf_);
  if (n > 0 && std::fwrite(buf_, 1, n, file_) != n) failed_ = true;
  pos_ = buf_;
}

void TextFile::close() {
  if (!file_) return;
  flush();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw std::runtime_error("cannot write '" + path_ + "'");
}

}  // namespace cov::report
