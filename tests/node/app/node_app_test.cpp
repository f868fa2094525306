#include "node/app/node_app.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>

#include "core/app/program.hpp"
#include "tests/support/test_config.hpp"
#include "tests/support/test_domain.hpp"

namespace aar::node {
namespace {

// RunNode end to end inside one process: the simulator, the DDS entities, the loop and publisher
// threads and, with `demo`, a scenario player on a participant of its own.

constexpr int kDomainBase = 52;  // this suite's DDS domain (test_domain.hpp)

// A demo of `duration_s` at `rate_hz` plays the frames at t = k / rate_hz for k = 0 ...
// duration_s * rate_hz, both ends included, and in lock-step the node steps once per frame tick,
// so both counts are duration_s * rate_hz + 1.
constexpr double kDemoDuration_s = 1.0;
constexpr double kRate_hz = 100.0;
constexpr int kDemoFrames = 101;

Config DemoConfig() {
  return test::TestConfig({test::DomainSetting(kDomainBase), "node.timing=lockstep"});
}

TEST(RunNode, AStopAlreadyAskedForEndsTheRunAtOnceAndCleanly) {
  const std::atomic<bool> stop{true};
  NodeRunOptions options;
  options.duration_s = 30.0;  // would run 30 s if the stop flag were not read
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunNode(DemoConfig(), options, stop), kExitOk);
  // set-up (linearisation, DDS entities) and shutdown only: far less than the 30 s asked for
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST(RunNode, ALockstepDemoStepsOnceForEveryFrameThePlayerSends) {
  const std::atomic<bool> stop{false};
  NodeRunOptions options;
  options.demo = true;
  options.scenario = test::ScenarioPath("straight");
  options.duration_s = kDemoDuration_s;
  options.status_line = true;
  testing::internal::CaptureStderr();
  const int code = RunNode(DemoConfig(), options, stop);
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, kExitOk) << err;
  EXPECT_NE(err.find("demo played " + std::to_string(kDemoFrames) + " frames\n"), std::string::npos)
      << err;
  EXPECT_NE(err.find(std::to_string(kDemoFrames) + " frames at " +
                     std::to_string(static_cast<int>(kRate_hz)) + " Hz (lock-step)"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("not discovered"), std::string::npos) << err;
}

}  // namespace
}  // namespace aar::node
