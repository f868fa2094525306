#include "node/app/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace aar::node {
namespace {

// The flag is process-wide and, once set, stays set (a stop is never taken back), so the two
// signals are checked in one test: the first raise sets it, the handler of the second must still
// be installed (the process would end otherwise).

TEST(StopSignals, SigtermAndSigintSetTheFlagInsteadOfEndingTheProcess) {
  const std::atomic<bool>& stop = InstallStopSignals();
  EXPECT_FALSE(stop.load());
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_TRUE(stop.load());
  ASSERT_EQ(std::raise(SIGINT), 0);  // still handled: the test process goes on
  EXPECT_TRUE(stop.load());
  EXPECT_EQ(&InstallStopSignals(), &stop);  // one flag for the process
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace
}  // namespace aar::node
