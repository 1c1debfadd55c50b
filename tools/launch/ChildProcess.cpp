#include "ChildProcess.h"

#include <cov/net/Clock.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace cov::launch {

ChildProcess::ChildProcess(std::string name, const std::string& exe,
                           const std::vector<std::string>& args, int nice)
    : name_(std::move(name)) {
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork for " + name_ + ": " + std::strerror(errno));
  if (pid_ == 0) {
    setpgid(0, 0);
    if (nice != 0) setpriority(PRIO_PROCESS, 0, nice);  // best effort (see the header)
    struct sigaction sa {};
    sa.sa_handler = SIG_DFL;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "cov-launch: cannot start %s (%s): %s\n", name_.c_str(), argv[0],
                 std::strerror(errno));
    _exit(127);
  }
  setpgid(pid_, pid_);  // also from the parent: no race with the child's own call
}

bool ChildProcess::poll() {
  if (exited_) return true;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    exited_ = true;
    status_ = st;
  }
  return exited_;
}

void ChildProcess::signal(int sig) const {
  if (!exited_) kill(pid_, sig);
}

bool ChildProcess::succeeded() const {
  return exited_ && WIFEXITED(status_) && WEXITSTATUS(status_) == 0;
}

std::string ChildProcess::describe() const {
  if (!exited_) return "running";
  if (WIFEXITED(status_)) return "exit " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const int s = WTERMSIG(status_);
    return "killed by signal " + std::to_string(s) + " (" + strsignal(s) + ")";
  }
  return "ended (status " + std::to_string(status_) + ")";
}

void stopChildren(std::vector<ChildProcess>& children, double grace) {
  for (auto& c : children)
    if (!c.poll()) c.signal(SIGINT);
  const double until = net::nowSeconds() + grace;
  for (;;) {
    bool all = true;
    for (auto& c : children) all = c.poll() && all;
    if (all || net::nowSeconds() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& c : children)
    if (!c.poll()) {
      c.signal(SIGKILL);
      while (!c.poll()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

std::string executableDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

}  // namespace cov::launch
