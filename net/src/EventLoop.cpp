#include <cov/net/EventLoop.h>
#include <sys/select.h>

#include <cerrno>
#include <cmath>
#include <csignal>

namespace cov::net {

namespace {
volatile std::sig_atomic_t gStop = 0;
extern "C" void onStopSignal(int) { gStop = 1; }
}  // namespace

bool handleFor(lcm::LCM& lcm, double timeout) {
  const int fd = lcm.getFileno();
  fd_set fds;
  FD_ZERO(&fds);
  FD_SET(fd, &fds);
  const double t = timeout > 0.0 ? timeout : 0.0;
  timeval tv;
  tv.tv_sec = static_cast<long>(std::floor(t));
  tv.tv_usec = static_cast<long>((t - std::floor(t)) * 1e6);
  const int r = select(fd + 1, &fds, nullptr, nullptr, &tv);
  if (r <= 0) return false;  // timeout, or EINTR from a stop signal
  return lcm.handle() == 0;
}

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return gStop != 0; }

}  // namespace cov::net
