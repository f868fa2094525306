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

}  // namespace aar
