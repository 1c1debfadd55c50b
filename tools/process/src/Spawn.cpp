#include <cov/process/Spawn.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <system_error>

extern char** environ;

namespace cov::process {

namespace {

// What the child writes into the pipe when a step fails.
struct ChildFailure {
  int step;
  int error;
};

// Child side, after fork(): async-signal-safe calls only, on data prepared before fork().
[[noreturn]] void failInChild(int pipeFd, SpawnStep step) {
  const ChildFailure f{static_cast<int>(step), errno};
  // Nothing to do if the parent cannot be told: it then sees the exit status alone.
  [[maybe_unused]] const ssize_t n = ::write(pipeFd, &f, sizeof f);
  ::_exit(step == SpawnStep::kExec ? 127 : 126);
}

// Opens `path` onto each of `targets` and closes the spare descriptor, unless open() returned
// one of the targets itself (the parent ran with it closed).
bool redirect(const char* path, int flags, const int* targets, int count) {
  const int fd = ::open(path, flags, 0644);
  if (fd < 0) return false;
  bool spare = true;
  for (int i = 0; i < count; ++i) {
    if (fd == targets[i]) {
      spare = false;
    } else if (::dup2(fd, targets[i]) < 0) {
      return false;
    }
  }
  if (spare) ::close(fd);
  return true;
}

// Marks every descriptor above stderr close-on-exec, so that the program gets stdin, stdout and
// stderr alone: libraries (LCM's sockets and pipes) open theirs without O_CLOEXEC. The report
// pipe is close-on-exec already and stays usable until exec. close_range where the kernel has
// CLOSE_RANGE_CLOEXEC (Linux 5.11), else fcntl on each descriptor below `openMax`.
void closeOnExecAboveStderr(long openMax) {
  if (::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) == 0) return;
  for (long fd = 3; fd < openMax; ++fd) {
    const int flags = ::fcntl(static_cast<int>(fd), F_GETFD);
    if (flags >= 0) ::fcntl(static_cast<int>(fd), F_SETFD, flags | FD_CLOEXEC);
  }
}

[[noreturn]] void runChild(int pipeFd, const SpawnOptions& o, char* const* argv, char* const* envp,
                           long openMax) {
  if (o.ownProcessGroup) ::setpgid(0, 0);
  if (o.defaultStopSignals) {
    struct sigaction sa {};
    sa.sa_handler = SIG_DFL;
    ::sigaction(SIGINT, &sa, nullptr);
    ::sigaction(SIGTERM, &sa, nullptr);
  }
  if (!o.workDir.empty() && ::chdir(o.workDir.c_str()) != 0)
    failInChild(pipeFd, SpawnStep::kWorkDir);
  const int in[] = {STDIN_FILENO}, out[] = {STDOUT_FILENO, STDERR_FILENO};
  if (!o.stdinFile.empty() && !redirect(o.stdinFile.c_str(), O_RDONLY, in, 1))
    failInChild(pipeFd, SpawnStep::kStdin);
  if (!o.outputFile.empty() &&
      !redirect(o.outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, out, 2))
    failInChild(pipeFd, SpawnStep::kOutput);
  closeOnExecAboveStderr(openMax);
  ::execve(argv[0], argv, envp);
  failInChild(pipeFd, SpawnStep::kExec);
}

// Reads the child's report: nothing (the pipe closed on exec) or one ChildFailure.
Spawned readOutcome(pid_t pid, int pipeFd) {
  Spawned s;
  s.pid = pid;
  ChildFailure f{};
  ssize_t n;
  do n = ::read(pipeFd, &f, sizeof f);
  while (n < 0 && errno == EINTR);
  ::close(pipeFd);
  if (n == static_cast<ssize_t>(sizeof f)) {
    s.failed = static_cast<SpawnStep>(f.step);
    s.error = f.error;
  }
  return s;
}

}  // namespace

std::string findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* env = std::getenv("PATH");
  std::stringstream folders(env ? env : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(folders, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

Spawned spawn(const std::string& program, const std::vector<std::string>& args,
              const SpawnOptions& options) {
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  char* const* envp = environ;
  const long openMax = ::sysconf(_SC_OPEN_MAX);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "pipe()");
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(e, std::generic_category(), "fork()");
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], options, argv.data(), envp, openMax);
  }
  ::close(fds[1]);
  // Also from the parent: whichever of the two calls runs first, the group exists before
  // anyone signals it.
  if (options.ownProcessGroup) ::setpgid(pid, pid);
  if (options.nice != 0) ::setpriority(PRIO_PROCESS, static_cast<id_t>(pid), options.nice);
  return readOutcome(pid, fds[0]);
}

std::optional<int> waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::nullopt;
  return status;
}

}  // namespace cov::process
