#include <cov/analysis/LogReader.h>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace cov::analysis {

namespace {

constexpr std::uint32_t kSync = 0xEDA1DA01u;  // lcm_eventlog's sync word

std::uint64_t bigEndian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LogReader::LogReader(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "rb"), &std::fclose) {
  if (!file_) throw std::runtime_error("cannot open the log '" + path + "'");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read the size of the log '" + path + "'");
  fileBytes_ = static_cast<std::int64_t>(size);
  Header h;
  if (!headerAt(0, h))
    throw std::runtime_error("'" + path + "' is not an LCM log (" +
                             (fileBytes_ < kHeaderBytes
                                  ? std::to_string(fileBytes_) + " bytes, less than one event)"
                                  : std::string("it does not start with an event)")));
}

bool LogReader::headerAt(std::int64_t offset, Header& h) {
  std::array<unsigned char, kHeaderBytes> b{};
  if (fileBytes_ - offset < kHeaderBytes || std::fseek(file_.get(), offset, SEEK_SET) != 0 ||
      std::fread(b.data(), 1, b.size(), file_.get()) != b.size())
    return false;
  if (bigEndian(b.data(), 4) != kSync) return false;
  h.number = static_cast<std::int64_t>(bigEndian(b.data() + 4, 8));
  h.timestamp = static_cast<std::int64_t>(bigEndian(b.data() + 12, 8));
  h.channelBytes = static_cast<std::int32_t>(bigEndian(b.data() + 20, 4));
  h.dataBytes = static_cast<std::int32_t>(bigEndian(b.data() + 24, 4));
  // In 64 bits: no sum of the two lengths can overflow.
  const std::int64_t left = fileBytes_ - offset - kHeaderBytes;
  return h.channelBytes >= 1 && h.channelBytes <= kMaxChannel && h.dataBytes >= 0 &&
         static_cast<std::int64_t>(h.channelBytes) + h.dataBytes <= left;
}

std::int64_t LogReader::nextSync(std::int64_t from) {
  // One pass over the rest of the file, a byte at a time through stdio's buffer.
  if (std::fseek(file_.get(), from, SEEK_SET) != 0) return -1;
  std::uint32_t window = 0;
  for (std::int64_t at = from; at < fileBytes_; ++at) {
    const int c = std::fgetc(file_.get());
    if (c == EOF) return -1;
    window = (window << 8) | static_cast<std::uint32_t>(c);
    if (at - from >= 3 && window == kSync) return at - 3;
  }
  return -1;
}

const lcm::LogEvent* LogReader::next() {
  Header h;
  while (offset_ < fileBytes_ && !headerAt(offset_, h)) {
    // Damage, or a partial last event: the next sync word, if any, starts the next event.
    const std::int64_t sync = nextSync(offset_ + 1);
    if (sync < 0) return nullptr;  // a partial event up to the end: trailingBytes()
    ++damaged_;
    skipped_ += sync - offset_;
    offset_ = sync;
  }
  if (offset_ >= fileBytes_) return nullptr;
  const auto channel = static_cast<std::size_t>(h.channelBytes);
  const auto bytes = static_cast<std::size_t>(h.dataBytes);
  data_.resize(channel + bytes);  // fits in the file: headerAt checked it
  if (std::fread(data_.data(), 1, data_.size(), file_.get()) != data_.size()) return nullptr;
  event_.eventnum = h.number;
  event_.timestamp = h.timestamp;
  event_.channel.assign(data_.data(), channel);
  event_.datalen = h.dataBytes;
  event_.data = data_.data() + channel;
  ++events_;
  if (lastNumber_ >= 0 && h.number > lastNumber_ + 1) numberGaps_ += h.number - lastNumber_ - 1;
  lastNumber_ = h.number;
  offset_ += kHeaderBytes + static_cast<std::int64_t>(data_.size());
  goodOffset_ = offset_;
  return &event_;
}

}  // namespace cov::analysis
