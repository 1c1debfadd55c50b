#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace cov::process {

/// Where `program` is: itself when it holds a '/', else the first executable regular file
/// `dir/program` over the folders of $PATH (/usr/bin:/bin when PATH is unset, "." for an
/// empty entry), as execvp would search. Empty when there is none.
std::string findProgram(const std::string& program);

/// How the child is set up between fork() and exec.
struct SpawnOptions {
  std::string workDir;          //!< the child's working directory (empty: the parent's)
  std::string stdinFile;        //!< opened read-only as stdin (empty: inherited)
  std::string outputFile;       //!< created or truncated as stdout and stderr, relative to workDir
                                //!< (empty: inherited)
  bool ownProcessGroup{false};  //!< a process group of its own (setpgid), so that a
                                //!< terminal's Ctrl-C does not reach it
  bool defaultStopSignals{false};  //!< SIGINT and SIGTERM back to their default action
  int nice{0};  //!< scheduling priority; set by the parent, best effort (setpriority is not
                //!< async-signal-safe; a user without CAP_SYS_NICE cannot go below 0)
};

/// The step of the child's set-up that failed before exec.
enum class SpawnStep { kNone, kWorkDir, kStdin, kOutput, kExec };

/// A started child. When a set-up step failed, the child has already ended (exit status 126,
/// or 127 when exec failed) and must still be reaped by the caller (waitFor or waitpid).
struct Spawned {
  pid_t pid{-1};
  SpawnStep failed{SpawnStep::kNone};
  int error{0};  //!< errno of the failed step
  bool started() const { return failed == SpawnStep::kNone; }
};

/// Starts `program` (a path: see findProgram) with `args` as argv[1..] and this process's
/// environment. argv, envp and every path are prepared before fork(); after it the child makes
/// only async-signal-safe calls (setpgid, sigaction, chdir, open, dup2, close, close_range or
/// fcntl, execve, write, _exit), so this is safe in a multi-threaded program. The program
/// inherits stdin, stdout and stderr alone: every other descriptor is closed on exec, also
/// those a library opened without O_CLOEXEC. The child reports a failed step and its
/// errno through a close-on-exec pipe, which the parent reads until exec closes it: on return
/// the outcome is known. @throw std::system_error when pipe() or fork() fails
Spawned spawn(const std::string& program, const std::vector<std::string>& args,
              const SpawnOptions& options = {});

/// Waits for the child to end (waitpid, retried on EINTR). @return its wait status, or
/// nothing when waitpid fails (errno says why)
std::optional<int> waitFor(pid_t pid);

}  // namespace cov::process
