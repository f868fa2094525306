#pragma once
/// \file
/// Runs a program to completion for a test and captures its exit code, stdout and stderr.

#include <string>
#include <vector>

namespace aar::test {

/// What a finished program left behind.
struct CommandResult {
  int exit_code = -1;  ///< exit status, or 128 + signal
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Runs `command` through /bin/sh with a time limit [s]; a program still running then is killed
/// (exit_code 128 + SIGKILL).
CommandResult RunCommand(const std::string& command, int timeout_s = 60);

/// Runs `argv` (argv[0] looked up in PATH) without a shell, each argument passed as it is, with
/// a time limit [s] as RunCommand has.
CommandResult RunArgv(const std::vector<std::string>& argv, int timeout_s = 60);

}  // namespace aar::test
