#pragma once

#include <cstdint>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>
#include <vector>

namespace cov::analysis {

/// Reads an lcm-logger file event by event, in the format itself, trusting none of its length
/// fields (docs/PLATFORM.md "LCM": liblcm's reader allocates what a header says). An event is
/// the sync word 0xEDA1DA01, the event number (int64), the timestamp (int64, µs), the
/// channel's length (int32) and the data's (int32), all big-endian, then the channel and the
/// data. Each header is checked against the bytes left in the file before anything is read:
/// - a file that does not start with a whole event header is not an LCM log (the constructor
///   throws: a 0-byte, random or text file);
/// - a header whose lengths do not fit (a channel of 0 or more than kMaxChannel bytes, data
///   past the end of the file), or a missing sync word, is damage: the reader skips to the next
///   sync word after it and counts the bytes skipped; with no further sync word the file ends
///   in a partial event (a log cut mid-write, or one lcm-logger is still writing) and the
///   reader stops at the last whole event, reporting the trailing bytes.
class LogReader {
 public:
  /// The longest channel name taken: LCM's limit is 63 bytes.
  static constexpr std::int32_t kMaxChannel = 255;
  /// Bytes of an event's header.
  static constexpr std::int64_t kHeaderBytes = 28;

  /// @throw std::runtime_error when the file cannot be opened, or "is not an LCM log"
  explicit LogReader(const std::string& path);

  /// The next whole event, or null at the end (valid until the next call).
  const lcm::LogEvent* next();

  std::int64_t events() const { return events_; }
  /// Bytes up to the end of the last whole event.
  std::int64_t goodBytes() const { return goodOffset_; }
  /// The file's size.
  std::int64_t fileBytes() const { return fileBytes_; }
  /// Bytes after the last whole event (0: the log ends cleanly).
  std::int64_t trailingBytes() const { return fileBytes_ - goodOffset_; }
  /// Bytes skipped over damaged events in the middle of the file.
  std::int64_t skippedBytes() const { return skipped_; }
  /// Damaged places skipped (a bad sync word or lengths that do not fit).
  std::int64_t damagedEvents() const { return damaged_; }
  /// Event numbers that lcm-logger skipped (it numbers every event it writes).
  std::int64_t eventNumberGaps() const { return numberGaps_; }

 private:
  struct Header {
    std::int64_t number{0}, timestamp{0};
    std::int32_t channelBytes{0}, dataBytes{0};
  };
  // The header at offset_, when it is one and its event fits in the file.
  bool headerAt(std::int64_t offset, Header& h);
  // The offset of the next sync word after `from`, or -1.
  std::int64_t nextSync(std::int64_t from);

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::int64_t fileBytes_{0};
  std::int64_t offset_{0};  // where the next event is looked for
  std::int64_t events_{0};
  std::int64_t goodOffset_{0};
  std::int64_t skipped_{0};
  std::int64_t damaged_{0};
  std::int64_t lastNumber_{-1};
  std::int64_t numberGaps_{0};
  std::vector<char> data_;
  lcm::LogEvent event_{};
};

}  // namespace cov::analysis
