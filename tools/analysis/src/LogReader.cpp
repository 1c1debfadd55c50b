#include <cov/analysis/LogReader.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace cov::analysis {

LogReader::LogReader(const std::string& path)
    : path_(path), log_(std::make_unique<lcm::LogFile>(path, "r")) {
  if (!log_->good()) throw std::runtime_error("cannot open the log '" + path + "'");
}

const lcm::LogEvent* LogReader::next() {
  const lcm::LogEvent* e = log_->readNextEvent();
  if (e) {
    ++events_;
    if (lastNumber_ >= 0 && e->eventnum > lastNumber_ + 1)
      numberGaps_ += e->eventnum - lastNumber_ - 1;
    lastNumber_ = e->eventnum;
    goodOffset_ = static_cast<std::int64_t>(std::ftell(log_->getFilePtr()));
    return e;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  fileBytes_ = ec ? goodOffset_ : static_cast<std::int64_t>(size);
  return nullptr;
}

}  // namespace cov::analysis
