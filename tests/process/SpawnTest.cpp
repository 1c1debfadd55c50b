// cov::process::spawn: the child's set-up (working directory, stdin, output file, process
// group) and the failures it reports through the pipe, checked with /bin/sh and /bin/sleep.
#include <cov/process/Spawn.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cov::process {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) {
  const fs::path dir = fs::path(COV_TEST_TMP_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return fs::canonical(dir).string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int exitStatusOf(pid_t pid) {
  const std::optional<int> status = waitFor(pid);
  if (!status || !WIFEXITED(*status)) return -1;
  return WEXITSTATUS(*status);
}

TEST(Spawn, RunsInTheWorkingDirectoryWithStdinAndOutputRedirected) {
  const std::string dir = freshDir("redirect");
  SpawnOptions o;
  o.workDir = dir;
  o.stdinFile = "/dev/null";
  o.outputFile = "out.log";  // relative to workDir
  // pwd on stdout, a line on stderr, and cat reading the empty stdin: all into out.log.
  const Spawned s = spawn("/bin/sh", {"-c", "pwd; echo to-stderr >&2; cat; exit 3"}, o);
  ASSERT_TRUE(s.started());
  EXPECT_EQ(exitStatusOf(s.pid), 3);
  EXPECT_EQ(readFile(dir + "/out.log"), dir + "\nto-stderr\n");
}

TEST(Spawn, TheProgramInheritsNoDescriptorButStdinStdoutAndStderr) {
  // A descriptor opened without O_CLOEXEC, as LCM opens its sockets and pipes.
  const int leaky = ::open("/dev/null", O_RDONLY);
  ASSERT_GT(leaky, 2);
  const std::string fd = std::to_string(leaky);
  // The shell lists its own descriptors: /proc/$$/fd holds 0, 1, 2 and nothing of ours.
  const Spawned s = spawn("/bin/sh", {"-c", "test -e /proc/$$/fd/" + fd + " && exit 4; exit 0"});
  ASSERT_TRUE(s.started());
  EXPECT_EQ(exitStatusOf(s.pid), 0) << "descriptor " << fd << " reached the program";
  ::close(leaky);
}

TEST(Spawn, RedirectsStdinWhenTheParentHasItClosed) {
  // With fd 0 closed, open() in the child returns 0 itself: the redirect must keep it.
  const std::string dir = freshDir("closed-stdin");
  { std::ofstream(dir + "/in.txt") << "line\n"; }
  const int saved = ::dup(STDIN_FILENO);
  ASSERT_GE(saved, 0);
  ::close(STDIN_FILENO);
  SpawnOptions o;
  o.workDir = dir;
  o.stdinFile = dir + "/in.txt";
  o.outputFile = "out.log";
  const Spawned s = spawn("/bin/sh", {"-c", "cat"}, o);
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  ASSERT_TRUE(s.started());
  EXPECT_EQ(exitStatusOf(s.pid), 0);
  EXPECT_EQ(readFile(dir + "/out.log"), "line\n");
}

TEST(Spawn, ReportsAProgramThatCannotBeExecutedWithItsErrno) {
  const Spawned s = spawn("/nonexistent/program", {});
  EXPECT_EQ(s.failed, SpawnStep::kExec);
  EXPECT_EQ(s.error, ENOENT);
  EXPECT_FALSE(s.started());
  EXPECT_EQ(exitStatusOf(s.pid), 127);
}

TEST(Spawn, ReportsAWorkingDirectoryThatCannotBeEnteredBeforeExec) {
  SpawnOptions o;
  o.workDir = "/nonexistent/folder";
  const Spawned s = spawn("/bin/sh", {"-c", "exit 0"}, o);
  EXPECT_EQ(s.failed, SpawnStep::kWorkDir);
  EXPECT_EQ(s.error, ENOENT);
  EXPECT_EQ(exitStatusOf(s.pid), 126);
}

TEST(Spawn, ReportsAnOutputFileThatCannotBeWritten) {
  SpawnOptions o;
  o.outputFile = "/nonexistent/folder/out.log";
  const Spawned s = spawn("/bin/sh", {"-c", "exit 0"}, o);
  EXPECT_EQ(s.failed, SpawnStep::kOutput);
  EXPECT_EQ(s.error, ENOENT);
  EXPECT_EQ(exitStatusOf(s.pid), 126);
}

TEST(Spawn, PutsTheChildInAProcessGroupOfItsOwn) {
  SpawnOptions o;
  o.ownProcessGroup = true;
  const Spawned s = spawn("/bin/sleep", {"10"}, o);
  ASSERT_TRUE(s.started());
  EXPECT_EQ(::getpgid(s.pid), s.pid);
  EXPECT_NE(::getpgid(s.pid), ::getpgid(0));
  ::kill(s.pid, SIGKILL);
  const std::optional<int> status = waitFor(s.pid);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFSIGNALED(*status));
  EXPECT_EQ(WTERMSIG(*status), SIGKILL);
}

TEST(FindProgram, SearchesThePathForANameAndKeepsAPath) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved ? saved : "";
  const std::string dir = freshDir("path");
  {
    std::ofstream(dir + "/tool") << "#!/bin/sh\n";
    std::ofstream(dir + "/not-executable") << "#!/bin/sh\n";
  }
  fs::permissions(dir + "/tool", fs::perms::owner_all);
  ::setenv("PATH", ("/nonexistent:" + dir).c_str(), 1);
  EXPECT_EQ(findProgram("tool"), dir + "/tool");
  EXPECT_EQ(findProgram("not-executable"), "");  // not executable: skipped
  EXPECT_EQ(findProgram("missing"), "");
  EXPECT_EQ(findProgram("./relative/tool"), "./relative/tool");  // a '/': taken as it is
  ::setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace cov::process
