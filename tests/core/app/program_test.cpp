#include "core/app/program.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

namespace aar {
namespace {

// RunGuarded is the one place where exceptions become exit codes (DESIGN.md §8): each kind of
// failure must give its code and exactly one line on stderr that starts with the program's name.

int OneLine(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  return lines;
}

TEST(RunGuarded, PassesTheBodysExitCodeThrough) {
  EXPECT_EQ(RunGuarded("prog", [] { return kExitOk; }), kExitOk);
  EXPECT_EQ(RunGuarded("prog", [] { return 7; }), 7);
}

TEST(RunGuarded, AConfigErrorIsBadInputWithOneLineNamingTheProgram) {
  testing::internal::CaptureStderr();
  const int code = RunGuarded(
      "aar_x", []() -> int { throw ConfigError("cfg.yaml:3: hose.length_m: -1 m: must be > 0"); });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_EQ(err, "aar_x: cfg.yaml:3: hose.length_m: -1 m: must be > 0\n");
  EXPECT_EQ(OneLine(err), 1);
}

TEST(RunGuarded, AnInputErrorIsBadInput) {
  testing::internal::CaptureStderr();
  const int code = RunGuarded("aar_x", []() -> int { throw InputError("--rate: nan"); });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_EQ(err, "aar_x: --rate: nan\n");
}

TEST(RunGuarded, AnyOtherStandardExceptionIsAFailedComputation) {
  testing::internal::CaptureStderr();
  const int code =
      RunGuarded("aar_x", []() -> int { throw std::runtime_error("solver did not converge"); });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err, "aar_x: error: solver did not converge\n");
}

TEST(RunGuarded, ANonStandardExceptionIsAFailedComputationAndDoesNotEscape) {
  testing::internal::CaptureStderr();
  const int code = RunGuarded("aar_x", []() -> int { throw 42; });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err, "aar_x: error: unknown exception\n");
}

int ReturnsArgc(int argc, char** /*argv*/) { return argc; }
int FailsToSetUp(int /*argc*/, char** /*argv*/) { throw std::bad_alloc(); }

TEST(RunProgramMain, PassesTheBodysExitCodeThrough) {
  char name[] = "aar_x";
  char* argv[] = {name, nullptr};
  EXPECT_EQ(RunProgramMain("aar_x", ReturnsArgc, 1, argv), 1);
}

TEST(RunProgramMain, AFailedSetUpIsAFailureWithOneLineAndDoesNotEscape) {
  char name[] = "aar_x";
  char* argv[] = {name, nullptr};
  testing::internal::CaptureStderr();
  const int code = RunProgramMain("aar_x", FailsToSetUp, 1, argv);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err, "aar_x: error: could not set up the command line\n");
}

}  // namespace
}  // namespace aar
