#include "node/player/scenario_player.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/config/scenario_file.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "tests/support/test_config.hpp"
#include "tests/support/test_domain.hpp"

namespace aar::node {
namespace {
namespace dds = eprosima::fastdds::dds;

/// Every AircraftState a reader takes, in order.
class Collector : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) samples_.push_back(FromAircraftState(sample_, 0, 0));
    }
  }
  std::vector<AircraftSample> samples() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }

 private:
  std::mutex mutex_;
  ::aar::AircraftState sample_;
  std::vector<AircraftSample> samples_;
};

TEST(ScenarioPlayer, FrameKCarriesTheScenariosStatesAtKOverTheRate) {
  const Config config = test::TestConfig();
  const Scenario scenario = LoadScenario(test::ScenarioPath("approach"));
  Participant host(DefaultQosProfileFile(), test::TestDomain(45));
  Participant listener(DefaultQosProfileFile(), test::TestDomain(45));
  Collector collector;
  dds::DataReader* reader = listener.CreateReader(
      listener.GetTopic(kTopicAircraftState, dds::TypeSupport(new AircraftStatePubSubType)),
      "aircraft_state_reader");
  reader->set_listener(&collector);
  PlayerOptions options;
  options.rate_hz = 50.0;
  options.duration_s = 1.0;
  ScenarioPlayer player(host, config, scenario, options);
  const std::atomic<bool> stop{false};
  const PlayerReport report = player.Run(stop);
  EXPECT_TRUE(report.matched);
  // frames 0 .. duration x rate, both ends included
  EXPECT_EQ(report.frames, 51u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last samples' delivery
  reader->set_listener(nullptr);
  const std::vector<AircraftSample> got = collector.samples();
  // best effort on loopback at 50 Hz: every sample normally arrives; a loaded machine may lose a
  // few, so at least nine in ten must, and every one that does must be exact
  int tanker = 0;
  for (const AircraftSample& s : got) {
    if (s.id != static_cast<std::uint32_t>(scenario.tanker_id)) continue;
    ++tanker;
    const SimInputs expected =
        ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), s.sim_time_s);
    EXPECT_EQ(s.p_WB, expected.tanker.p_WB) << s.sim_time_s;
    EXPECT_EQ(s.v_WB, expected.tanker.v_WB) << s.sim_time_s;
    EXPECT_EQ(s.role, AircraftRole::kTanker);
    // the frame index on the scenario's time grid, from 1
    EXPECT_EQ(s.sequence, static_cast<std::uint64_t>(std::llround(s.sim_time_s * 50.0)) + 1);
  }
  EXPECT_GE(tanker, 46);
  EXPECT_LE(tanker, 51);
}

/// Frame rate of the lock-step plays without a node [Hz].
constexpr double kLockstepRate_hz = 100.0;

/// Plays the straight scenario in lock-step at kLockstepRate_hz with no node on the domain, with
/// the durations and timeouts of `options`.
PlayerReport PlayLockstepWithoutANode(PlayerOptions options) {
  const Config config = test::TestConfig();
  const Scenario scenario = LoadScenario(test::ScenarioPath("straight"));
  Participant host(DefaultQosProfileFile(), test::TestDomain(46));
  options.rate_hz = kLockstepRate_hz;
  options.lockstep = true;
  ScenarioPlayer player(host, config, scenario, options);
  const std::atomic<bool> stop{false};
  return player.Run(stop);
}

TEST(ScenarioPlayer, WithoutANodeEveryLockStepFrameTimesOutAndIsCounted) {
  PlayerOptions options;
  options.duration_s = 0.05;
  options.ack_timeout_s = 0.01;
  options.discovery_timeout_s = 0.1;
  const PlayerReport report = PlayLockstepWithoutANode(options);
  EXPECT_FALSE(report.matched);
  EXPECT_EQ(report.frames, 6u);
  EXPECT_EQ(report.ack_timeouts, report.frames);
}

TEST(ScenarioPlayer, APacedLockStepKeepsEachFrameToItsSlot) {
  // no node: each frame's wait for its answer ends at the 1 ms timeout; paced, frame k is not
  // written before k slots of 1/rate have passed, so 11 frames take at least 10 slots (a lower
  // bound: the sleeps cannot end early), unpaced about 11 timeouts
  PlayerOptions options;
  options.duration_s = 0.1;
  options.lockstep_pacing = true;
  options.ack_timeout_s = 0.001;
  options.discovery_timeout_s = 0.01;
  const auto start = std::chrono::steady_clock::now();
  const PlayerReport report = PlayLockstepWithoutANode(options);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(report.frames, 11u);
  const double slots_s = static_cast<double>(report.frames - 1) / kLockstepRate_hz;
  EXPECT_GE(elapsed_s, slots_s + options.discovery_timeout_s);
}

}  // namespace
}  // namespace aar::node
