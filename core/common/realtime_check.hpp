#pragma once
/// \file
/// A mechanical check of the real-time contract: inside a RealTimeSection, Eigen may not allocate
/// (EIGEN_RUNTIME_NO_MALLOC, defined for the project's debug builds: an allocation there stops
/// the program with Eigen's assertion). Eigen's switch is one flag for the whole process, not
/// per thread, so the check is armed only by a program that steps on one thread and builds
/// nothing elsewhere meanwhile (EnableRealTimeAllocationChecks(): aar_sim, the core tests); the
/// multi-threaded node relies on the zero-allocation tests (tests/support/alloc_counter.hpp),
/// which count every allocation of the stepping thread. Without EIGEN_RUNTIME_NO_MALLOC (release
/// builds) a section costs nothing.

namespace aar {

/// Arms the check for the rest of the process (single-threaded programs only, see above).
/// Not real-time safe.
void EnableRealTimeAllocationChecks() noexcept;

/// True when the check is armed and compiled in.
bool RealTimeAllocationChecksEnabled() noexcept;

/// Forbids Eigen allocations for its lifetime when the check is armed. Nestable. Real-time safe.
class RealTimeSection {
 public:
  RealTimeSection() noexcept;
  ~RealTimeSection();
  RealTimeSection(const RealTimeSection&) = delete;
  RealTimeSection& operator=(const RealTimeSection&) = delete;

 private:
  bool armed_ = false;    // this section changed Eigen's flag
  bool previous_ = true;  // Eigen's flag before it
};

}  // namespace aar
