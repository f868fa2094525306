#pragma once
/// \file
/// Reduced lengths for the heaviest comparisons under the sanitizers. An instrumented build runs
/// the modal and reference models several times slower; AAR_TEST_REDUCED=1 (set by the test
/// presets asan-ubsan and tsan) makes those tests check fewer frequencies or cases, each against
/// the same tolerance, so that they still fail on an error at every point they check. Any other
/// value, or none, runs the full lengths.

#include <cstdlib>
#include <string_view>

namespace aar::test {

/// True when AAR_TEST_REDUCED is "1".
inline bool ReducedTestLengths() {
  const char* text = std::getenv("AAR_TEST_REDUCED");
  return text != nullptr && std::string_view(text) == "1";
}

/// `full`, or `reduced` when ReducedTestLengths().
template <class T>
T FullOrReduced(T full, T reduced) {
  return ReducedTestLengths() ? reduced : full;
}

}  // namespace aar::test
