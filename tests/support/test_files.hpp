#pragma once
/// \file
/// Helpers of the loader tests: a fresh folder for a test's files, and the one-line message of a
/// rejected input.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace aar::test {

/// The folder `suite`/`name` under the build tree (AAR_BINARY_DIR), emptied and made anew.
inline std::filesystem::path FreshFolder(const std::string& suite, const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(AAR_BINARY_DIR) / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The message of the `Error` that `load()` throws, checked to be one line; a test failure
/// naming `what` and "" when `load()` accepts.
template <class Error, class Load>
std::string OneLineError(Load&& load, const std::string& what) {
  try {
    load();
    ADD_FAILURE() << "accepted " << what;
  } catch (const Error& e) {
    std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  return "";
}

}  // namespace aar::test
