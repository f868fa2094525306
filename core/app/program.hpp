#pragma once
/// \file
/// The boundary of every aar program: exceptions become exit codes here, and only here
/// (DESIGN.md §8: 0 ok, 2 bad input or configuration). Not real-time safe.

#include <functional>

#include "core/common/errors.hpp"

namespace aar {

/// Exit codes shared by every program.
enum ExitCode : int {
  kExitOk = 0,        ///< success
  kExitFailure = 1,   ///< the work itself failed (e.g. a solver did not converge)
  kExitBadInput = 2,  ///< bad command line, file or configuration
};

/// Runs `body` and returns its exit code. ConfigError and InputError print one line
/// "program: message" to stderr and give kExitBadInput; any other exception prints one line and
/// gives kExitFailure. Never lets an exception escape.
int RunGuarded(const char* program, const std::function<int()>& body) noexcept;

/// main() of a program whose `main_body(argc, argv)` builds its command line and runs its work
/// through RunGuarded: what can still escape is a failure of that set-up itself (memory running
/// out), which prints "program: error: could not set up the command line" and gives
/// kExitFailure. Never lets an exception escape.
int RunProgramMain(const char* program, int (*main_body)(int, char**), int argc,
                   char** argv) noexcept;

}  // namespace aar
