#include "Progress.h"

#include <string>

namespace cov::run {

namespace {
std::string clock(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", s / 60, s % 60);
  return buf;
}
}  // namespace

Progress::Progress(int total, bool terminal)
    : total_(total), terminal_(terminal), start_(std::chrono::steady_clock::now()) {
  draw(0);
}

void Progress::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw(++done_);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_) std::fputc('\n', stderr);
}

void Progress::draw(int done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = done > 0 ? elapsed * (total_ - done) / done : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
    std::fprintf(stderr, "\r[%s%s] %d/%d runs, %s elapsed, %s left ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done, total_,
                 clock(elapsed).c_str(), done > 0 ? clock(left).c_str() : "?");
    std::fflush(stderr);
    return;
  }
  const int decile = total_ > 0 ? 10 * done / total_ : 10;
  if (decile == lastReported_ && done != total_) return;
  lastReported_ = decile;
  std::fprintf(stderr, "progress: %d/%d runs, %s elapsed, %s left\n", done, total_,
               clock(elapsed).c_str(), done > 0 ? clock(left).c_str() : "?");
}

}  // namespace cov::run
