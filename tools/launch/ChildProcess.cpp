#include "ChildProcess.h"

#include <cov/net/Clock.h>
#include <cov/process/Spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace cov::launch {

ChildProcess::ChildProcess(std::string name, const std::string& exe,
                           const std::vector<std::string>& args, int nice)
    : name_(std::move(name)), exe_(exe), args_(args), nice_(nice) {
  start();
}

void ChildProcess::restart() {
  if (!poll()) return;
  exited_ = false;
  status_ = 0;
  statusKnown_ = true;
  ++restarts_;
  start();
}

void ChildProcess::start() {
  process::SpawnOptions o;
  o.ownProcessGroup = true;
  o.defaultStopSignals = true;
  o.nice = nice_;
  const std::string& exe = exe_;
  const std::string path = process::findProgram(exe);
  process::Spawned s;
  try {
    s = process::spawn(path.empty() ? exe : path, args_, o);
  } catch (const std::system_error& e) {
    throw std::runtime_error("fork for " + name_ + ": " + e.code().message());
  }
  pid_ = s.pid;
  startedAt_ = net::nowSeconds();
  // The child has ended with status 126 (a set-up step) or 127 (exec), which poll() reports as
  // the child's exit.
  if (!s.started())
    std::fprintf(stderr, "cov-launch: cannot start %s (%s): %s\n", name_.c_str(), exe.c_str(),
                 std::strerror(s.error));
}

bool ChildProcess::poll() {
  if (exited_) return true;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    exited_ = true;
    status_ = st;
  } else if (r < 0 && errno == ECHILD) {  // reaped elsewhere: gone, its status unknown
    exited_ = true;
    statusKnown_ = false;
  }
  return exited_;
}

void ChildProcess::signal(int sig) const {
  if (!exited_) kill(pid_, sig);
}

bool ChildProcess::succeeded() const {
  return exited_ && statusKnown_ && WIFEXITED(status_) && WEXITSTATUS(status_) == 0;
}

std::string ChildProcess::describe() const {
  if (!exited_) return "running";
  if (!statusKnown_) return "ended (status unknown)";
  if (WIFEXITED(status_)) return "exit " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const int s = WTERMSIG(status_);
    return "killed by signal " + std::to_string(s) + " (" + strsignal(s) + ")";
  }
  return "ended (status " + std::to_string(status_) + ")";
}

void stopChildren(std::vector<ChildProcess>& children, double grace,
                  const std::function<bool(const ChildProcess&)>& which) {
  auto taken = [&](const ChildProcess& c) { return !which || which(c); };
  for (auto& c : children)
    if (taken(c) && !c.poll()) c.signal(SIGINT);
  const double until = net::nowSeconds() + grace;
  for (;;) {
    bool all = true;
    for (auto& c : children) all = (!taken(c) || c.poll()) && all;
    if (all || net::nowSeconds() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& c : children)
    if (taken(c) && !c.poll()) {
      c.signal(SIGKILL);
      while (!c.poll()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

std::string executableDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

}  // namespace cov::launch
