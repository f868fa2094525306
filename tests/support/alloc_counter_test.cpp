#include "tests/support/alloc_counter.hpp"

#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace aar::test {
namespace {

TEST(AllocationCounter, CountsEveryAllocationOfThisThread) {
  AllocationCounter counter;
  auto a = std::make_unique<int>(1);
  std::vector<double> v(100);
  EXPECT_EQ(counter.count(), 2u);
}

TEST(AllocationCounter, IgnoresOtherThreads) {
  AllocationCounter counter;
  std::uint64_t other = 0;
  std::thread t([&] {
    std::vector<int> v(10);
    other = ThreadAllocations();
  });
  const std::uint64_t after_spawn = counter.count();  // std::thread itself allocates here
  t.join();
  EXPECT_GE(other, 1u);
  EXPECT_EQ(counter.count(), after_spawn);
}

TEST(AllocationCounter, CountsMallocsThatBypassOperatorNew) {
  if (!MallocsCounted()) GTEST_SKIP() << "the malloc family is not interposed in this build";
  AllocationCounter counter;
  // volatile: a malloc whose block is freed unused may be elided by the compiler
  void* volatile p = std::malloc(64);  // NOLINT: the call under test
  EXPECT_EQ(counter.count(), 0u);      // not through operator new
  EXPECT_EQ(counter.mallocs(), 1u);
  std::free(p);  // NOLINT
  // a dynamic Eigen temporary: Eigen's aligned_malloc, not operator new
  const Eigen::VectorXd a = Eigen::VectorXd::Ones(50);
  const std::uint64_t before = counter.mallocs();
  const double sum = (a + a).eval().sum();
  EXPECT_EQ(sum, 100.0);
  EXPECT_EQ(counter.mallocs(), before + 1u);
}

TEST(AllocationCounter, ZeroWhenNothingIsAllocated) {
  std::vector<double> v(10);
  AllocationCounter counter;
  for (double& x : v) x = 2.0 * x + 1.0;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(counter.mallocs(), 0u);
}

}  // namespace
}  // namespace aar::test
