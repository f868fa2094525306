#include "node/player/scenario_player.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/config/scenario_file.hpp"
#include "node/dds/convert.hpp"
#include "node/rt/periodic_schedule.hpp"

namespace aar::node {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr std::int64_t kAckPollNs = 50'000;  // lock-step: poll for the HoseState [ns]
// the node's writers learn of a new reader a little after the reader learns of them: keep
// announcing the first frame's readiness this long after matching
constexpr auto kMatchSettle = std::chrono::milliseconds(200);

}  // namespace

struct ScenarioPlayer::Impl {
  ScenarioGeometry geometry;
  const Scenario& scenario;
  PlayerOptions options;
  dds::DataWriter* state_writer = nullptr;
  dds::DataWriter* tick_writer = nullptr;
  dds::DataReader* hose_reader = nullptr;
  ::aar::AircraftState state;
  ::aar::FrameTick tick;
  ::aar::HoseState hose;
  dds::SampleInfo info;

  Impl(const Config& c, const Scenario& s, const PlayerOptions& o)
      : geometry(ScenarioGeometryFromConfig(c)), scenario(s), options(o) {}

  bool WaitForMatch(const std::atomic<bool>& stop) const {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(options.discovery_timeout_s);
    while (std::chrono::steady_clock::now() < deadline && !stop.load()) {
      dds::PublicationMatchedStatus st;
      state_writer->get_publication_matched_status(st);
      bool ok = st.current_count > 0;
      if (options.lockstep) {
        dds::PublicationMatchedStatus ticks;
        tick_writer->get_publication_matched_status(ticks);
        dds::SubscriptionMatchedStatus hoses;
        hose_reader->get_subscription_matched_status(hoses);
        ok = ok && ticks.current_count > 0 && hoses.current_count > 0;
      }
      if (ok) {
        std::this_thread::sleep_for(kMatchSettle);
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  // lock-step: waits for a HoseState computed from the tanker state of time t
  bool WaitForAck(double t, const std::atomic<bool>& stop) {
    const std::int64_t deadline =
        MonotonicNowNs() + static_cast<std::int64_t>(options.ack_timeout_s * 1e9);
    while (MonotonicNowNs() < deadline && !stop.load()) {
      while (hose_reader->take_next_sample(&hose, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && hose.tanker_sim_time_s() >= t) return true;
      }
      std::this_thread::sleep_for(std::chrono::nanoseconds(kAckPollNs));
    }
    return false;
  }
};

ScenarioPlayer::ScenarioPlayer(Participant& participant, const Config& config,
                               const Scenario& scenario, const PlayerOptions& options)
    : impl_(new Impl(config, scenario, options)) {
  Participant& p = participant;
  impl_->state_writer = p.CreateWriter(
      p.GetTopic(kTopicAircraftState, dds::TypeSupport(new ::aar::AircraftStatePubSubType)),
      "aircraft_state_writer");
  if (options.lockstep) {
    impl_->tick_writer = p.CreateWriter(
        p.GetTopic(kTopicFrameTick, dds::TypeSupport(new ::aar::FrameTickPubSubType)),
        "frame_tick_writer");
    impl_->hose_reader = p.CreateReader(
        p.GetTopic(kTopicHoseState, dds::TypeSupport(new ::aar::HoseStatePubSubType)),
        "hose_state_reader");
  }
}

ScenarioPlayer::~ScenarioPlayer() { delete impl_; }

PlayerReport ScenarioPlayer::Run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  PlayerReport report;
  report.matched = m.WaitForMatch(stop);
  const double duration =
      m.options.duration_s > 0.0 ? m.options.duration_s : m.scenario.duration_s - m.options.start_s;
  const double dt = 1.0 / m.options.rate_hz;
  const auto n_frames = static_cast<std::uint64_t>(std::floor(duration / dt + 1e-9)) + 1;
  const std::int64_t period_ns = static_cast<std::int64_t>(std::llround(dt * 1e9));
  std::int64_t deadline = MonotonicNowNs();
  for (std::uint64_t k = 0; k < n_frames && !stop.load(); ++k) {
    const double t = m.options.start_s + static_cast<double>(k) * dt;
    const SimInputs in = ScenarioInputsAt(m.scenario, m.geometry, t);
    // the frame index on the scenario's time grid: a restarted player continues the sequence
    const auto sequence = static_cast<std::uint64_t>(std::llround(t * m.options.rate_hz)) + 1;
    ToAircraftState(
        SampleFromKinematics(in.tanker, m.scenario.tanker_id, AircraftRole::kTanker, t, sequence),
        m.state);
    m.state_writer->write(&m.state);
    if (in.receiver_present) {
      ToAircraftState(SampleFromKinematics(in.receiver, m.scenario.receiver.id,
                                           AircraftRole::kReceiver, t, sequence),
                      m.state);
      m.state_writer->write(&m.state);
    }
    ++report.frames;
    if (m.options.lockstep) {
      m.tick.frame(k);
      m.tick.sim_time_s(t);
      m.tick_writer->write(&m.tick);
      if (!m.WaitForAck(t, stop)) ++report.ack_timeouts;
    }
    if (m.options.lockstep ? m.options.lockstep_pacing : m.options.realtime_pacing) {
      deadline += period_ns;
      SleepUntil(deadline, &stop);
    }
  }
  return report;
}

}  // namespace aar::node
