#include "core/sim/scenario_run.hpp"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/scenario_file.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

/// A simulator that records what it was given and rejects every `reject_every`-th step.
class RecordingSimulator final : public HoseSimulator {
 public:
  explicit RecordingSimulator(double dt, int reject_every) : dt_(dt), reject_every_(reject_every) {}
  SimStatus Step(const SimInputs& inputs) noexcept override {
    inputs_.push_back(inputs);
    outputs_.frame = inputs_.size();
    return reject_every_ > 0 && inputs_.size() % static_cast<std::size_t>(reject_every_) == 0
               ? SimStatus::kBadInput
               : SimStatus::kOk;
  }
  const SimOutputs& outputs() const noexcept override { return outputs_; }
  double dt() const noexcept override { return dt_; }
  void Reset() override { inputs_.clear(); }
  void ShapeA(int, Vec3*) const override {}
  const char* name() const noexcept override { return "recording"; }
  const std::vector<SimInputs>& inputs() const { return inputs_; }

 private:
  double dt_;
  int reject_every_;
  std::vector<SimInputs> inputs_;
  SimOutputs outputs_;
};

TEST(ScenarioRun, FramesAreTheRoundedDurationOverTheStep) {
  Scenario s;
  s.duration_s = 10.0;
  EXPECT_EQ(ScenarioFrames(s, 0.01), 1000);
  EXPECT_EQ(ScenarioFrames(s, 0.003), 3333);  // 3333.3 rounds down
  s.duration_s = 0.025;
  EXPECT_EQ(ScenarioFrames(s, 0.01), 3);  // 2.5 rounds away from zero
  EXPECT_EQ(ScenarioFrames(s, 0.0), 0);   // no step, no frames
}

TEST(ScenarioRun, FrameKGetsTheScenariosInputsAtKTimesTheStepAndRejectionsAreCounted) {
  const Config config = test::TestConfig();
  const Scenario scenario = LoadScenario(test::ScenarioPath("approach"));
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  constexpr double kDt_s = 0.02;
  constexpr int kRejectEvery = 7;
  RecordingSimulator sim(kDt_s, kRejectEvery);
  std::int64_t calls = 0;
  const ScenarioRunSummary summary = RunScenario(
      sim, scenario, geometry, [&](std::int64_t k, const SimInputs&, const SimOutputs& o) {
        EXPECT_EQ(k, calls);
        EXPECT_EQ(o.frame, static_cast<std::uint64_t>(k + 1));  // called after the step
        ++calls;
      });
  const std::int64_t frames = ScenarioFrames(scenario, kDt_s);
  EXPECT_EQ(summary.frames, frames);
  EXPECT_EQ(calls, frames);
  EXPECT_EQ(summary.rejected, frames / kRejectEvery);
  ASSERT_EQ(static_cast<std::int64_t>(sim.inputs().size()), frames);
  for (std::int64_t k : {std::int64_t{0}, frames / 2, frames - 1}) {
    const SimInputs expected = ScenarioInputsAt(scenario, geometry, static_cast<double>(k) * kDt_s);
    const SimInputs& got = sim.inputs()[static_cast<std::size_t>(k)];
    EXPECT_EQ(got.tanker.p_WB, expected.tanker.p_WB) << k;
    EXPECT_EQ(got.tanker.v_WB, expected.tanker.v_WB) << k;
    EXPECT_EQ(got.receiver_present, expected.receiver_present) << k;
    EXPECT_EQ(got.receiver.p_WB, expected.receiver.p_WB) << k;
  }
  EXPECT_GE(summary.wall_seconds, 0.0);
  EXPECT_GE(summary.cpu_seconds, 0.0);
}

}  // namespace
}  // namespace aar
