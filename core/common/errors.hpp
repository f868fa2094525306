#pragma once
/// \file
/// The error types of every layer. Loading and construction throw them (never a real-time step);
/// each program's boundary (core/app/program.hpp) turns them into exit code 2 with one line.

#include <stdexcept>

namespace aar {

/// Invalid configuration or parameters: one line naming the file (or --set), the key, the value
/// and its unit, and the rule it broke.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input that is not configuration: a missing or malformed file, a bad argument.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aar
