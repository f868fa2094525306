#pragma once
/// \file
/// Counts heap allocations made by the current thread, for zero-allocation guards around steps
/// and loop iterations (like Drake's LimitMalloc). Linking this file replaces the global
/// operator new/delete of the test program with counting versions, and (with glibc, outside the
/// sanitizers, which own malloc themselves) interposes malloc, calloc, realloc and the aligned
/// forms, so that allocations which bypass operator new (Eigen's aligned_malloc of a dynamic
/// temporary, C library calls) are counted too, in every build type.

#include <cstdint>

namespace aar::test {

/// Counts the calling thread's allocations between construction and count().
class AllocationCounter {
 public:
  AllocationCounter();
  /// Allocations (operator new of any form, malloc through new) by this thread since construction.
  [[nodiscard]] std::uint64_t count() const;
  /// Calls of the malloc family (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign;
  /// operator new's among them) by this thread since construction; 0 when MallocsCounted() is
  /// false.
  [[nodiscard]] std::uint64_t mallocs() const;

 private:
  std::uint64_t start_;
  std::uint64_t malloc_start_;
};

/// Whether this build interposes the malloc family (glibc without a sanitizer).
bool MallocsCounted();

/// Allocations made by the calling thread since it started.
std::uint64_t ThreadAllocations();

}  // namespace aar::test
