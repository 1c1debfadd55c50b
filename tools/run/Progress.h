#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>

namespace cov::run {

/// Progress of a batch of runs on stderr: a bar redrawn in place on a terminal, plain lines
/// (about every 10 %) otherwise, so logs stay readable.
class Progress {
 public:
  Progress(int total, bool terminal);
  /// One more run finished. Thread-safe.
  void tick();
  /// Ends the bar's line.
  void finish();

 private:
  void draw(int done);

  int total_;
  bool terminal_;
  int done_{0};
  int lastReported_{-1};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace cov::run
