#include "core/app/cli.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/app/program.hpp"

namespace aar::cli {
namespace {

/// Parses `args` (after the program name) into an app with a finite, ranged number option
/// --seconds and a finite three-number option --point; returns Parse's result.
int ParseNumbers(std::vector<std::string> args) {
  CLI::App app("test", "test");
  double seconds = 1.0;
  std::vector<double> point;
  app.add_option("--seconds", seconds)->check(FiniteNumber())->check(CLI::Range(0.1, 600.0));
  app.add_option("--point", point)->expected(3)->check(FiniteNumber());
  std::vector<char*> argv;
  std::string name = "test";
  argv.push_back(name.data());
  for (std::string& a : args) argv.push_back(a.data());
  return Parse(app, static_cast<int>(argv.size()), argv.data());
}

TEST(FiniteNumber, AcceptsAFiniteNumberInRange) {
  EXPECT_EQ(ParseNumbers({"--seconds", "2.5", "--point", "1", "-2", "3e2"}), -1);
}

TEST(FiniteNumber, RefusesNanAndInfinitiesWhichRangesLetThrough) {
  for (const char* v : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999"}) {
    EXPECT_EQ(ParseNumbers({"--seconds", v}), kExitBadInput) << v;
  }
}

TEST(FiniteNumber, RefusesANonFiniteElementOfAList) {
  EXPECT_EQ(ParseNumbers({"--point", "1", "nan", "3"}), kExitBadInput);
}

TEST(FiniteNumber, RangesStillApplyAfterIt) {
  EXPECT_EQ(ParseNumbers({"--seconds", "0"}), kExitBadInput);
  EXPECT_EQ(ParseNumbers({"--seconds", "1e308"}), kExitBadInput);
  EXPECT_EQ(ParseNumbers({"--seconds", "abc"}), kExitBadInput);
}

}  // namespace
}  // namespace aar::cli
