#include "core/common/realtime_check.hpp"

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace aar {
namespace {

#ifdef EIGEN_RUNTIME_NO_MALLOC

TEST(RealTimeCheck, ASectionForbidsEigenAllocationsAndNestedSectionsRestoreTheFlag) {
  EnableRealTimeAllocationChecks();
  ASSERT_TRUE(RealTimeAllocationChecksEnabled());
  EXPECT_TRUE(Eigen::internal::is_malloc_allowed());
  {
    const RealTimeSection outer;
    EXPECT_FALSE(Eigen::internal::is_malloc_allowed());
    {
      const RealTimeSection inner;
      EXPECT_FALSE(Eigen::internal::is_malloc_allowed());
    }
    EXPECT_FALSE(Eigen::internal::is_malloc_allowed());  // the inner one restored "forbidden"
  }
  EXPECT_TRUE(Eigen::internal::is_malloc_allowed());
}

TEST(RealTimeCheckDeathTest, AnEigenAllocationInsideASectionStopsTheProgram) {
  EnableRealTimeAllocationChecks();
  EXPECT_DEATH(
      {
        const RealTimeSection section;
        Eigen::VectorXd v(64);  // a heap allocation: Eigen's assertion fires
        v.setZero();
      },
      "");
}

#else

TEST(RealTimeCheck, WithoutTheDebugSwitchASectionIsFreeAndTheCheckReportsItselfOff) {
  // release builds: arming changes nothing, a section leaves Eigen free to allocate
  EnableRealTimeAllocationChecks();
  EXPECT_FALSE(RealTimeAllocationChecksEnabled());
  const RealTimeSection section;
  Eigen::VectorXd v(64);
  v.setOnes();
  EXPECT_EQ(v.sum(), 64.0);
}

#endif

}  // namespace
}  // namespace aar
