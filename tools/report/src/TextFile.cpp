#include <cov/report/TextFile.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace cov::report {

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
