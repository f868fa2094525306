#pragma once
/// \file
/// Stored golden values of full runs (tests/data/golden.txt): a test that finds a different value
/// fails and prints the new one. A golden value changes only when the numerics change on purpose;
/// the line is then updated with the reason in the commit message.

#include <fstream>
#include <sstream>
#include <string>

namespace aar::test {

/// True when this build is of the toolchain the golden values were stored with (GCC on x86-64,
/// the `ci` preset's compiler). Another compiler may order or fold some floating-point sums
/// differently (Clang at -O1 in the `asan-ubsan` preset gives other final bits for the same run),
/// so there a test checks run-to-run identity and replay, and not the stored bits.
inline constexpr bool kGoldenToolchain =
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    true;
#else
    false;
#endif

/// Path of the golden-value file.
inline std::string GoldenPath() { return std::string(AAR_SOURCE_DIR) + "/tests/data/golden.txt"; }

/// The golden value stored under `key` ("key value" lines, '#' starts a comment), or "" when the
/// file has no such key.
inline std::string StoredGolden(const std::string& key) {
  std::ifstream in(GoldenPath());
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string k;
    std::string v;
    if (fields >> k >> v && k == key) return v;
  }
  return "";
}

}  // namespace aar::test
