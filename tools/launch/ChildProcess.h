#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace cov::launch {

/// A child process of cov-launch, in its own process group (so that a terminal's Ctrl-C
/// reaches cov-launch alone, which then stops the children in order).
class ChildProcess {
 public:
  /// Starts `exe` (a path, or a name looked up in PATH) with `args`, at scheduling priority
  /// `nice` (negative: ahead of the other processes; kept at the parent's when the system
  /// refuses it, as it does to a user without CAP_SYS_NICE). @throw std::runtime_error
  ChildProcess(std::string name, const std::string& exe, const std::vector<std::string>& args,
               int nice = 0);

  const std::string& name() const { return name_; }
  /// Starts the program again with the same command, once it has ended (--on-exit restart).
  /// @throw std::runtime_error
  void restart();
  /// Times restart() started it again.
  int restarts() const { return restarts_; }
  /// When it was last started [s, net::nowSeconds()].
  double startedAt() const { return startedAt_; }
  pid_t pid() const { return pid_; }
  bool running() const { return !exited_; }
  /// Reaps the child if it has ended. @return true when it is (now or before) ended.
  bool poll();
  void signal(int sig) const;
  /// "exit 0", "exit 3", "killed by signal 9 (SIGKILL)".
  std::string describe() const;
  /// 0 for a clean exit, else non-zero.
  bool succeeded() const;

 private:
  void start();

  std::string name_;
  std::string exe_;
  std::vector<std::string> args_;
  int nice_{0};
  int restarts_{0};
  double startedAt_{0.0};
  pid_t pid_{-1};
  bool exited_{false};
  int status_{0};
  bool statusKnown_{true};  //!< false when waitpid found the child already reaped (ECHILD)
};

/// Stops the running children (those `which` takes, when given): SIGINT, then SIGKILL to those
/// still running after `grace` s.
void stopChildren(std::vector<ChildProcess>& children, double grace,
                  const std::function<bool(const ChildProcess&)>& which = {});

/// The folder holding this executable (/proc/self/exe), where the sibling tools are.
std::string executableDir();

}  // namespace cov::launch
