#pragma once

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

namespace cov::analysis {

/// Reads an lcm-logger file event by event (lcm::LogFile) and tells, at the end, whether the
/// file ends cleanly. A file cut mid-write (or one that lcm-logger is still writing) ends with
/// a partial event: LogFile returns null there; the reader reports where the last whole event
/// ended and how many bytes follow it.
class LogReader {
 public:
  /// @throw std::runtime_error when the file cannot be opened.
  explicit LogReader(const std::string& path);

  /// The next whole event, or null at the end (valid until the next call).
  const lcm::LogEvent* next();

  std::int64_t events() const { return events_; }
  /// Bytes up to the end of the last whole event.
  std::int64_t goodBytes() const { return goodOffset_; }
  /// The file's size when the end was reached.
  std::int64_t fileBytes() const { return fileBytes_; }
  /// Bytes after the last whole event (0: the log ends cleanly).
  std::int64_t trailingBytes() const { return fileBytes_ - goodOffset_; }
  /// Event numbers that lcm-logger skipped (it numbers every event it writes).
  std::int64_t eventNumberGaps() const { return numberGaps_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  std::int64_t events_{0};
  std::int64_t goodOffset_{0};
  std::int64_t fileBytes_{0};
  std::int64_t lastNumber_{-1};
  std::int64_t numberGaps_{0};
};

}  // namespace cov::analysis
