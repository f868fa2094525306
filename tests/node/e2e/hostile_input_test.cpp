// A hostile publisher: every kind of bad AircraftState (NaN in every field, absurd but finite
// air data, sequence and time far ahead, roles outside the enum), a burst of 10 000 samples per
// second, SimControl spam with hostile parameter text and FrameTick abuse, against aar_node in
// its own process. The node must count each reason, keep stepping without a gap in its frames,
// never publish a non-finite number, refuse every hostile command, and keep following the real
// host. A second test: a second writer on the tanker's id, and a host restart.

#include <signal.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "node/rt/periodic_schedule.hpp"
#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"

namespace aar::test::e2e {
namespace {

constexpr double kStopWait_s = 5.0;  // only bounds a failing run
constexpr double kGoodRate_hz = 50.0;
constexpr int kEachBad = 10;           // rounds of every bad kind
constexpr double kBurstRate_hz = 1e4;  // the burst: 10 000 samples per second ...
constexpr double kBurstSeconds = 1.0;  // ... for 1 s
constexpr int kStatusRunning = 0;      // ModelStatus of the IDL
constexpr int kCommandRejected = 3;    // CommandResult of the IDL

using Spoil = std::function<void(node::AircraftSample&)>;

// One setter per scalar of an AircraftState's payload: each puts `v` into its field.
std::vector<Spoil> EveryField(double v) {
  std::vector<Spoil> f;
  for (int i = 0; i < 3; ++i) {
    f.push_back([=](node::AircraftSample& s) { s.p_WB[i] = v; });
    f.push_back([=](node::AircraftSample& s) { s.v_WB[i] = v; });
    f.push_back([=](node::AircraftSample& s) { s.a_WB[i] = v; });
    f.push_back([=](node::AircraftSample& s) { s.w_WB_B[i] = v; });
  }
  f.push_back([=](node::AircraftSample& s) { s.q_WB.w() = v; });
  f.push_back([=](node::AircraftSample& s) { s.q_WB.x() = v; });
  f.push_back([=](node::AircraftSample& s) { s.q_WB.y() = v; });
  f.push_back([=](node::AircraftSample& s) { s.q_WB.z() = v; });
  f.push_back([=](node::AircraftSample& s) { s.true_airspeed_mps = v; });
  f.push_back([=](node::AircraftSample& s) { s.alpha_rad = v; });
  f.push_back([=](node::AircraftSample& s) { s.beta_rad = v; });
  f.push_back([=](node::AircraftSample& s) { s.pressure_altitude_m = v; });
  f.push_back([=](node::AircraftSample& s) { s.sim_time_s = v; });
  return f;
}

TEST(HostileInput, EveryReasonIsCountedAndTheOutputsStayFiniteAndGapFree) {
  const int kDomain = TestDomain(44);
  const auto dir = ScratchDir("hostile");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {}), (dir / "node.log").string());
  std::array<int, node::kRejectReasonCount> sent{};
  int commands_sent = 0;
  std::uint64_t real_max_sequence = 0;
  const auto kHose = static_cast<std::uint32_t>(LoadConfig(DefaultConfigPath()).node.hose_id);
  {
    Host host(kDomain);
    auto* control = host.participant().CreateWriter(
        host.participant().GetTopic(node::kTopicSimControl, eprosima::fastdds::dds::TypeSupport(
                                                                new ::aar::SimControlPubSubType)),
        "sim_control_writer");
    auto* ticks = host.participant().CreateWriter(
        host.participant().GetTopic(node::kTopicFrameTick, eprosima::fastdds::dds::TypeSupport(
                                                               new ::aar::FrameTickPubSubType)),
        "frame_tick_writer");
    double t = 0.0;
    std::uint64_t seq = 0;
    auto good = [&] {
      t += 1.0 / kGoodRate_hz;
      host.Write(LevelTanker(t, ++seq));
      real_max_sequence = seq;
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kGoodRate_hz));
    };
    for (int k = 0; k < 100; ++k) good();  // 2 s of good flight first
    using R = node::RejectReason;
    auto bad = [&](R reason, const Spoil& spoil) {
      node::AircraftSample s = LevelTanker(t + 0.5 / kGoodRate_hz, seq + 1);
      spoil(s);
      host.Write(s);
      ++sent[static_cast<std::size_t>(reason)];
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Spoil> nans = EveryField(nan);
    const std::vector<Spoil> infs = EveryField(-inf);
    // the hostile commands: the mapping form, file paths, keys off the list, an unknown command
    const std::vector<std::string> texts = {
        "node={rate_hz: 10, publish_rate_hz: 10}", "hose={linear_density_kg_per_m: 1}",
        "flow={tanker_wake: {enabled: false}}",    "receiver.flow_table=/dev/zero",
        "node.qos_profile=/tmp/evil.xml",          "hose.axial_stiffness_N=1e308",
        "hose.normal_drag_coefficient=nan",        "x'; system('touch /tmp/aar_marker'); '"};
    auto command = [&](int kind, const std::string& text, std::uint32_t hose) {
      ::aar::SimControl c;
      c.hose_id(hose);
      c.sequence_number(static_cast<std::uint64_t>(node::WallClockNowNs()));
      c.command(static_cast<::aar::SimCommand>(kind));
      c.hose_length_m(nan);
      std::snprintf(c.parameter_set().data(), c.parameter_set().size(), "%s", text.c_str());
      control->write(&c);
    };
    for (int k = 0; k < kEachBad; ++k) {
      for (const Spoil& spoil : nans) bad(R::kNonFinite, spoil);
      for (const Spoil& spoil : infs) bad(R::kNonFinite, spoil);
      // absurd but finite air data and kinematics
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.true_airspeed_mps = 0.0; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.true_airspeed_mps = 1e5; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.alpha_rad = 1.0; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.beta_rad = -1.0; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.pressure_altitude_m = 1e5; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.p_WB.z() = -1e12; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.v_WB.x() = 3e5; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.a_WB.y() = 1e4; });
      bad(R::kOutOfRange, [&](node::AircraftSample& s) { s.w_WB_B.z() = 1e3; });
      // ordering: repeated, far ahead in sequence or time
      bad(R::kTimeNotMonotonic, [&](node::AircraftSample& s) { s.sim_time_s = t - 1.0; });
      bad(R::kTimeNotMonotonic, [&](node::AircraftSample& s) { s.sim_time_s = t + 1e6; });
      bad(R::kDuplicateSequence, [&](node::AircraftSample& s) { s.sequence = seq; });
      bad(R::kDuplicateSequence, [&](node::AircraftSample& s) {
        s.sequence = std::numeric_limits<std::uint64_t>::max() - 10;
      });
      bad(R::kUnknownId, [&](node::AircraftSample& s) { s.id = 77; });
      bad(R::kBadRole, [&](node::AircraftSample& s) { s.role = node::AircraftRole::kReceiver; });
      bad(R::kBadQuaternion, [&](node::AircraftSample& s) { s.q_WB = Quat(2.0, 0.0, 0.0, 0.0); });
      // a role value outside the enum
      ::aar::AircraftState raw;
      node::ToAircraftState(LevelTanker(t + 0.5 / kGoodRate_hz, seq + 1), raw);
      raw.role(static_cast<::aar::AircraftRole>(7));
      host.WriteRaw(raw);
      ++sent[static_cast<std::size_t>(R::kBadRole)];
      // hostile commands to this node's hose, an unknown command, and other hoses' traffic
      command(static_cast<int>(::aar::CMD_LOAD_PARAMETERS),
              texts[static_cast<std::size_t>(k) % texts.size()], kHose);
      command(99, "", kHose);
      command(static_cast<int>(::aar::CMD_SET_HOSE_EXTENSION), "", kHose);  // length NaN
      commands_sent += 3;
      command(static_cast<int>(::aar::CMD_FREEZE), "", 12345);  // not this node's hose
      // FrameTick abuse: the node is free-running and must not care
      ::aar::FrameTick tick;
      tick.frame(std::numeric_limits<std::uint64_t>::max());
      tick.sim_time_s(k % 2 == 0 ? nan : 1e300);
      ticks->write(&tick);
      good();
    }
    // SimControl spam: far more hostile parameter loads than the node's command ring holds
    for (int k = 0; k < 100; ++k) {
      command(static_cast<int>(::aar::CMD_LOAD_PARAMETERS), texts[0], kHose);
      ++commands_sent;
    }
    // the burst: valid, increasing samples 100x faster than the node's frame rate
    const auto start = std::chrono::steady_clock::now();
    const auto n = static_cast<int>(kBurstRate_hz * kBurstSeconds);
    for (int k = 0; k < n; ++k) {
      t += 1.0 / kBurstRate_hz;
      host.Write(LevelTanker(t, ++seq));
      real_max_sequence = seq;
      if (k % 10 == 9) {
        std::this_thread::sleep_until(start +
                                      std::chrono::duration<double>((k + 1) / kBurstRate_hz));
      }
    }
    for (int k = 0; k < 100; ++k) good();  // and 2 s of calm to report it
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);
  EXPECT_FALSE(std::filesystem::exists("/tmp/aar_marker"));

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "frame"), states.U(r - 1, "frame") + 1) << "row " << r;
  }
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    for (std::size_t c = 0; c < states.header.size(); ++c) {
      ASSERT_TRUE(std::isfinite(std::strtod(states.rows[r][c].c_str(), nullptr)))
          << states.header[c] << " row " << r;
    }
    // never stale, never a fault, always the real host's samples, no parameter ever loaded
    EXPECT_EQ(states.U(r, "status"), static_cast<unsigned long long>(kStatusRunning)) << r;
    EXPECT_LE(states.U(r, "tanker_sequence"), real_max_sequence) << "row " << r;
    EXPECT_EQ(states.U(r, "model_revision"), 1u) << "row " << r;
  }
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 0u);
  const std::size_t last = health.rows.size() - 1;
  // best effort may lose a sample on the way, never invent one: 1 <= counted <= sent
  for (std::size_t reason = 0; reason < node::kRejectReasonCount; ++reason) {
    const auto counted = health.U(last, "rejected_" + std::to_string(reason));
    if (sent[reason] > 0) {
      EXPECT_GE(counted, 1u) << "reason " << reason;
      EXPECT_LE(counted, static_cast<unsigned long long>(sent[reason])) << "reason " << reason;
    }
    RecordProperty("rejected_" + std::to_string(reason), std::to_string(counted));
  }
  EXPECT_EQ(health.U(last, "rejected_7"), 0u) << "no sample was dropped by a full input queue";
  EXPECT_EQ(health.U(last, "commands_accepted"), 0u);
  EXPECT_GE(health.U(last, "commands_rejected"), 1u);
  EXPECT_LE(health.U(last, "commands_rejected"), static_cast<unsigned long long>(commands_sent));
  EXPECT_EQ(health.U(last, "last_command_result"),
            static_cast<unsigned long long>(kCommandRejected));
  EXPECT_EQ(health.U(last, "second_writer_samples"), 0u);
  EXPECT_EQ(health.U(last, "host_restarts"), 0u);
  RecordProperty("commands_rejected", std::to_string(health.U(last, "commands_rejected")));
  RecordProperty("samples_accepted", std::to_string(health.U(last, "samples_accepted")));
  RecordProperty("overruns", std::to_string(health.U(last, "overruns")));
}

TEST(HostileInput, ASecondWriterOnTheTankersIdIsReportedAndAHostRestartIsFollowed) {
  const int kDomain = TestDomain(48);
  const auto dir = ScratchDir("restart");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {}), (dir / "node.log").string());
  constexpr std::uint64_t kIntruderSequence = 1'000'000;  // far ahead of the real host's
  constexpr double kSilence_s = 1.0;  // longer than node.input_timeout_s (0.5 s)
  auto pace = [] {
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kGoodRate_hz));
  };
  {
    Host real(kDomain);
    Host intruder(kDomain);  // another participant: another writer GUID
    double t = 0.0;
    std::uint64_t seq = 0;
    for (int k = 0; k < 100; ++k, pace()) real.Write(LevelTanker(t += 1.0 / kGoodRate_hz, ++seq));
    for (int k = 0; k < 50; ++k, pace()) {
      // the intruder claims the tanker's id with a far higher sequence and a later time
      node::AircraftSample s = LevelTanker(t + 100.0, kIntruderSequence + seq);
      s.p_WB.y() += 50.0;
      intruder.Write(s);
      real.Write(LevelTanker(t += 1.0 / kGoodRate_hz, ++seq));
    }
  }
  // both gone; the node holds. Then the host comes back as a new writer, starting over
  std::this_thread::sleep_for(std::chrono::duration<double>(kSilence_s));
  {
    Host restarted(kDomain);
    double t = 0.0;
    std::uint64_t seq = 0;
    for (int k = 0; k < 150; ++k, pace()) {
      restarted.Write(LevelTanker(t += 1.0 / kGoodRate_hz, ++seq));
    }
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    EXPECT_LT(states.U(r, "tanker_sequence"), kIntruderSequence) << "followed the intruder";
  }
  // the restarted host is followed: the last rows run on its (small) sequence numbers
  const std::size_t last_state = states.rows.size() - 1;
  EXPECT_EQ(states.U(last_state, "status"), static_cast<unsigned long long>(kStatusRunning));
  EXPECT_LE(states.U(last_state, "tanker_sequence"), 150u);
  EXPECT_GE(states.U(last_state, "tanker_sequence"), 100u);
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 0u);
  const std::size_t last = health.rows.size() - 1;
  EXPECT_GE(health.U(last, "second_writer_samples"), 1u);
  EXPECT_LE(health.U(last, "second_writer_samples"), 50u);
  EXPECT_EQ(health.U(last, "host_restarts"), 1u);
  RecordProperty("second_writer_samples", std::to_string(health.U(last, "second_writer_samples")));
}

}  // namespace
}  // namespace aar::test::e2e
