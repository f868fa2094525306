#include "tests/support/run_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace aar::test {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

CommandResult RunCommand(const std::string& command, int timeout_s) {
  char out_path[] = "/tmp/aar_test_outXXXXXX";
  char err_path[] = "/tmp/aar_test_errXXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  CommandResult r;
  if (out_fd < 0 || err_fd < 0) return r;
  const std::string full = "timeout -s KILL " + std::to_string(timeout_s) + " sh -c '" + command +
                           "' >" + out_path + " 2>" + err_path + " </dev/null";
  const int status = std::system(full.c_str());
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.exit_code = 128 + WTERMSIG(status);
  }
  r.out = Slurp(out_path);
  r.err = Slurp(err_path);
  std::remove(out_path);
  std::remove(err_path);
  return r;
}

CommandResult RunArgv(const std::vector<std::string>& argv, int timeout_s) {
  char out_path[] = "/tmp/aar_test_outXXXXXX";
  char err_path[] = "/tmp/aar_test_errXXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  CommandResult r;
  if (out_fd < 0 || err_fd < 0) return r;
  std::vector<std::string> full = {"timeout", "-s", "KILL", std::to_string(timeout_s)};
  full.insert(full.end(), argv.begin(), argv.end());
  std::vector<char*> args;
  for (std::string& a : full) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  pid_t pid = -1;
  if (posix_spawnp(&pid, "timeout", &actions, nullptr, args.data(), environ) == 0) {
    int status = 0;
    if (waitpid(pid, &status, 0) == pid) {
      if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  close(out_fd);
  close(err_fd);
  r.out = Slurp(out_path);
  r.err = Slurp(err_path);
  std::remove(out_path);
  std::remove(err_path);
  return r;
}

}  // namespace aar::test
