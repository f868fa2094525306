#include "tests/support/alloc_counter.hpp"

#include <cstddef>
#include <cstdlib>
#include <new>

// the sanitizers own malloc: interposing it there would bypass them
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AAR_COUNT_MALLOCS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define AAR_COUNT_MALLOCS 0
#endif
#endif
#if !defined(AAR_COUNT_MALLOCS) && defined(__GLIBC__)
#define AAR_COUNT_MALLOCS 1
#elif !defined(AAR_COUNT_MALLOCS)
#define AAR_COUNT_MALLOCS 0
#endif

namespace aar::test {
namespace {
thread_local std::uint64_t g_allocations = 0;
// trivially initialised (static TLS of the executable): safe inside malloc
thread_local std::uint64_t g_mallocs = 0;
}  // namespace

std::uint64_t ThreadAllocations() { return g_allocations; }

AllocationCounter::AllocationCounter() : start_(g_allocations), malloc_start_(g_mallocs) {}

std::uint64_t AllocationCounter::count() const { return g_allocations - start_; }

std::uint64_t AllocationCounter::mallocs() const { return g_mallocs - malloc_start_; }

bool MallocsCounted() { return AAR_COUNT_MALLOCS != 0; }

namespace detail {
/// One more call of the malloc family by this thread.
void CountMalloc() noexcept { ++g_mallocs; }
}  // namespace detail

namespace detail {
void* CountedAllocate(std::size_t size, std::size_t alignment) {
  ++g_allocations;
  if (size == 0) size = 1;
  void* p = alignment > alignof(std::max_align_t)
                ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                : std::malloc(size);
  return p;
}
}  // namespace detail

}  // namespace aar::test

using aar::test::detail::CountedAllocate;

void* operator new(std::size_t size) {
  if (void* p = CountedAllocate(size, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = CountedAllocate(size, 0)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t al) {
  if (void* p = CountedAllocate(size, static_cast<std::size_t>(al))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) {
  if (void* p = CountedAllocate(size, static_cast<std::size_t>(al))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return CountedAllocate(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return CountedAllocate(size, 0);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if AAR_COUNT_MALLOCS
// glibc's allocator under its internal names: the interposed entry points count and forward
// NOLINTBEGIN(bugprone-reserved-identifier, readability-inconsistent-declaration-parameter-name)
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;

void* malloc(std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  aar::test::detail::CountMalloc();
  constexpr int kInvalid = 22;   // EINVAL
  constexpr int kNoMemory = 12;  // ENOMEM
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return kInvalid;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return kNoMemory;
  *out = p;
  return 0;
}
}
// NOLINTEND(bugprone-reserved-identifier, readability-inconsistent-declaration-parameter-name)
#endif
