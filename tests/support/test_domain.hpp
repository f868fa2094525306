#pragma once
/// \file
/// DDS domains of the tests. Every test that opens a participant uses its own domain so that
/// tests cannot hear each other; AAR_TEST_DOMAIN_OFFSET (0 to 150, default 0) moves all of them
/// at once so that two test runs on one machine (two build trees, a developer's run beside CI)
/// stay apart too.

#include <cstdlib>
#include <string>

namespace aar::test {

/// Largest offset accepted: the highest base domain (70) plus this stays below the 232 of the
/// RTPS port mapping (7400 + 250 d must fit in 16 bits).
inline constexpr int kMaxTestDomainOffset = 150;

/// The domain a test with base domain `base` uses: base + AAR_TEST_DOMAIN_OFFSET (an offset
/// outside [0, kMaxTestDomainOffset] or not a number counts as 0).
inline int TestDomain(int base) {
  const char* text = std::getenv("AAR_TEST_DOMAIN_OFFSET");
  if (text == nullptr) return base;
  char* end = nullptr;
  const long offset = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || offset < 0 || offset > kMaxTestDomainOffset) return base;
  return base + static_cast<int>(offset);
}

/// "node.domain_id=<TestDomain(base)>", the --set that puts a program on that domain.
inline std::string DomainSetting(int base) {
  return "node.domain_id=" + std::to_string(TestDomain(base));
}

}  // namespace aar::test
