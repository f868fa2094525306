#include "core/app/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/app/program.hpp"

extern char** environ;

namespace aar::cli {
namespace {

/// A script file made by mkstemp in the temporary folder, removed when it goes.
class ScriptFile {
 public:
  explicit ScriptFile(const std::string& text) {
    const std::filesystem::path pattern = std::filesystem::temp_directory_path() / "aar_gp_XXXXXX";
    path_ = pattern.string();
    const int fd = mkstemp(path_.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary gnuplot script");
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(fd, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        close(fd);
        std::remove(path_.c_str());
        throw std::runtime_error("cannot write the temporary gnuplot script");
      }
      written += static_cast<std::size_t>(n);
    }
    close(fd);
  }
  ~ScriptFile() { std::remove(path_.c_str()); }
  ScriptFile(const ScriptFile&) = delete;
  ScriptFile& operator=(const ScriptFile&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

void RefuseControlCharacters(const std::string& what, const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", c);
      throw InputError(what + ": contains a control character (byte " + code + " at offset " +
                       std::to_string(i) + "); it cannot be used in a plot");
    }
  }
}

int RunProgram(const std::vector<std::string>& argv, int stdout_fd) {
  if (argv.empty()) return -1;
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (stdout_fd != STDOUT_FILENO) posix_spawn_file_actions_adddup2(&actions, stdout_fd, 1);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

void RunGnuplot(const std::string& script, const std::vector<GnuplotArgument>& arguments) {
  if (arguments.size() > kMaxGnuplotArguments) {
    throw InputError("a plot takes at most " + std::to_string(kMaxGnuplotArguments) +
                     " texts, got " + std::to_string(arguments.size()));
  }
  for (const GnuplotArgument& a : arguments) RefuseControlCharacters(a.what, a.value);
  const ScriptFile file(script);
  std::vector<std::string> argv = {"gnuplot", "-c", file.path()};
  for (const GnuplotArgument& a : arguments) argv.push_back(a.value);
  const int status = RunProgram(argv, STDERR_FILENO);
  if (status < 0) throw std::runtime_error("cannot start gnuplot (package gnuplot-nox)");
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) + ")");
  }
}

}  // namespace aar::cli
