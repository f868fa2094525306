// Faults around a free-running aar_node, each bounded in time: the host stops and comes back as a
// new participant; image generators join and leave a hundred times; the node is killed with
// SIGKILL and started again; one of two receivers vanishes mid-approach; an intruder bursts
// 10 000 samples per second on the tanker's id while SimControl is spammed at 1 kHz; a CPU hog
// at normal priority, and one at the loop's own priority on its CPU. The node must keep its
// outputs finite, count what it refused or missed, and come back by itself.

#include <pthread.h>
#include <sched.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "node/rt/periodic_schedule.hpp"
#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"

namespace aar::test::e2e {
namespace {
namespace fdds = eprosima::fastdds::dds;

constexpr double kStopWait_s = 5.0;  // only bounds a failing run
constexpr double kHostRate_hz = 50.0;
constexpr unsigned long long kRunning = 0;  // ModelStatus of the IDL
constexpr unsigned long long kHold = 1;
constexpr unsigned long long kFrozen = 2;

// The value of the NodeHealth counter `column` in the last report the recorder received before
// `time_ns` (wall clock), 0 if none came before it.
unsigned long long CounterBefore(const Csv& health, const char* column, std::int64_t time_ns) {
  unsigned long long value = 0;
  for (std::size_t r = 0; r < health.rows.size(); ++r) {
    if (health.D(r, "receive_time_ns") < static_cast<double>(time_ns)) value = health.U(r, column);
  }
  return value;
}

// Publishes straight and level tanker states for `seconds` of wall time from scenario time t0,
// sequence numbers t * rate + 1 (a host that starts over at t0 = 0 starts over at 1).
void Fly(Host& host, double t0, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  const auto n = static_cast<int>(seconds * kHostRate_hz);
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k / kHostRate_hz;
    host.Write(LevelTanker(t, static_cast<std::uint64_t>(std::llround(t * kHostRate_hz)) + 1));
    std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kHostRate_hz));
  }
}

void ExpectFramesConsecutive(const Csv& states) {
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "frame"), states.U(r - 1, "frame") + 1) << "row " << r;
  }
}

void ExpectEveryNumberFinite(const Csv& csv) {
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    for (std::size_t c = 0; c < csv.header.size(); ++c) {
      ASSERT_TRUE(std::isfinite(std::strtod(csv.rows[r][c].c_str(), nullptr)))
          << csv.header[c] << " row " << r;
    }
  }
}

std::vector<std::string> Coefficients(const Csv& states) {
  std::vector<std::string> c;
  for (const std::string& h : states.header) {
    if (h.rfind("c_", 0) == 0) c.push_back(h);
  }
  return c;
}

// The largest change of any coefficient from row r - 1 to row r over rows [from, to) [m].
double LargestStep(const Csv& states, std::size_t from, std::size_t to) {
  double largest = 0.0;
  for (std::size_t r = std::max<std::size_t>(from, 1); r < to; ++r) {
    for (const std::string& c : Coefficients(states)) {
      largest = std::max(largest, std::abs(states.D(r, c) - states.D(r - 1, c)));
    }
  }
  return largest;
}

// The statuses of `states`, run-length collapsed, and the first row of each run.
std::pair<std::vector<unsigned long long>, std::vector<std::size_t>> Phases(const Csv& states) {
  std::pair<std::vector<unsigned long long>, std::vector<std::size_t>> p;
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    const auto s = states.U(r, "status");
    if (p.first.empty() || p.first.back() != s) {
      p.first.push_back(s);
      p.second.push_back(r);
    }
  }
  return p;
}

TEST(Faults, TheHostStopsAndARestartedHostIsFollowedThroughHoldAndFreezeWithoutAJump) {
  const int kDomain = TestDomain(63);
  const auto dir = ScratchDir("host_restart");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {"node.input_timeout_s=0.3", "node.freeze_after_s=1.0"}),
                    (dir / "node.log").string());
  {
    auto host = std::make_unique<Host>(kDomain);
    Fly(*host, 0.0, 3.0);
    host.reset();  // the host's process ends: its participant and writer go
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    // a new host process: another writer, its scenario (time and sequence) started over
    host = std::make_unique<Host>(kDomain);
    Fly(*host, 0.0, 2.0);
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectFramesConsecutive(states);
  ExpectEveryNumberFinite(states);
  const auto [phases, starts] = Phases(states);
  ASSERT_EQ(phases, (std::vector<unsigned long long>{kRunning, kHold, kFrozen, kRunning}));
  // resumed from the frozen hose: the first step after it changes no coefficient by more than
  // the largest step of the first running phase (1 um floor for a hose at rest)
  constexpr double kFloor_m = 1e-6;
  const double largest = LargestStep(states, 1, starts[1]);
  const double resume = LargestStep(states, starts[3], starts[3] + 1);
  EXPECT_LE(resume, std::max(largest, kFloor_m));
  // the restarted host's own (small) sequence numbers drive the last phase
  EXPECT_LE(states.U(states.rows.size() - 1, "tanker_sequence"),
            static_cast<unsigned long long>(2.0 * kHostRate_hz) + 1);
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 0u);
  EXPECT_EQ(health.U(health.rows.size() - 1, "host_restarts"), 1u);
  EXPECT_EQ(health.U(health.rows.size() - 1, "second_writer_samples"), 0u);
  RecordProperty("resume_step_m", std::to_string(resume));
}

// One image generator's join: a reader of HoseModel (reliable, transient local) that must get
// the model within kModelWait_s.
constexpr double kModelWait_s = 5.0;

bool JoinAndGetTheModel(node::Participant& p, fdds::Topic* topic) {
  fdds::DataReader* reader = p.CreateReader(topic, "hose_model_reader");
  auto model = std::make_unique<::aar::HoseModel>();
  fdds::SampleInfo info;
  bool got = false;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kModelWait_s);
  while (!got && std::chrono::steady_clock::now() < deadline) {
    if (reader->take_next_sample(model.get(), &info) == ReturnCode_t::RETCODE_OK &&
        info.valid_data) {
      got = model->length_m() > 0.0;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  const_cast<fdds::Subscriber*>(reader->get_subscriber())->delete_datareader(reader);
  return got;
}

TEST(Faults, AHundredImageGeneratorsJoinAndLeaveEachGetsTheModelAndTheLoopNeverBlocks) {
  const int kDomain = TestDomain(64);
  const auto dir = ScratchDir("ig_churn");
  ChildProcess node(NodeCommand(kDomain, {}), (dir / "node.log").string());
  ChildProcess monitor(RecorderCommand(kDomain, dir), (dir / "monitor.log").string());
  constexpr int kJoins = 100;
  constexpr int kWholeParticipants = 5;  // of them, whole participants (new GUID prefix)
  int got = 0;
  std::int64_t first_join_ns = 0;
  std::int64_t last_leave_ns = 0;
  {
    Host host(kDomain);
    std::atomic<bool> flying{true};
    std::thread fly([&] {
      double t = 0.0;
      while (flying.load()) {
        Fly(host, t, 1.0);
        t += 1.0;
      }
    });
    std::this_thread::sleep_for(std::chrono::seconds(2));
    first_join_ns = node::WallClockNowNs();
    node::Participant ig(node::DefaultQosProfileFile(), kDomain);
    fdds::Topic* topic =
        ig.GetTopic(node::kTopicHoseModel, fdds::TypeSupport(new ::aar::HoseModelPubSubType));
    for (int k = 0; k < kJoins - kWholeParticipants; ++k) got += JoinAndGetTheModel(ig, topic);
    for (int k = 0; k < kWholeParticipants; ++k) {
      node::Participant whole(node::DefaultQosProfileFile(), kDomain);
      got += JoinAndGetTheModel(
          whole,
          whole.GetTopic(node::kTopicHoseModel, fdds::TypeSupport(new ::aar::HoseModelPubSubType)));
    }
    last_leave_ns = node::WallClockNowNs();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a NodeHealth after it
    flying.store(false);
    fly.join();
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(monitor.Stop(SIGINT, kStopWait_s), 0);
  EXPECT_EQ(got, kJoins) << "joiners without the HoseModel";

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectEveryNumberFinite(states);
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 2u);
  const unsigned long long blocked_before = CounterBefore(health, "blocked_frames", first_join_ns);
  const unsigned long long overruns_before = CounterBefore(health, "overruns", first_join_ns);
  const std::size_t last = health.rows.size() - 1;
  ASSERT_GT(health.D(last, "receive_time_ns"), static_cast<double>(last_leave_ns));
  // the loop thread never blocked in its work through the hundred joins (the DDS work of a
  // new reader stays on Fast DDS's threads); overruns are the machine's and only reported
  EXPECT_EQ(health.U(last, "blocked_frames"), blocked_before);
  EXPECT_EQ(health.U(last, "status"), kRunning);
  RecordProperty("join_seconds",
                 std::to_string(static_cast<double>(last_leave_ns - first_join_ns) * 1e-9));
  RecordProperty("overruns_during_joins",
                 std::to_string(health.U(last, "overruns") - overruns_before));
}

TEST(Faults, ANodeKilledWithSigkillStartsAgainAndLateJoinersGetTheModelAgain) {
  const int kDomain = TestDomain(65);
  const auto dir = ScratchDir("sigkill");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  auto node =
      std::make_unique<ChildProcess>(NodeCommand(kDomain, {}), (dir / "node1.log").string());
  unsigned long long frames_after_restart = 0;
  {
    Host host(kDomain);
    Fly(host, 0.0, 2.0);
    // killed without a chance to clean up: its shared-memory segments and ports stay behind
    EXPECT_EQ(node->Stop(SIGKILL, kStopWait_s), 128 + SIGKILL);
    Fly(host, 2.0, 0.5);
    node = std::make_unique<ChildProcess>(NodeCommand(kDomain, {}), (dir / "node2.log").string());
    Fly(host, 2.5, 3.0);
    // an image generator joining the restarted node gets its HoseModel
    ChildProcess ig(RecorderCommand(kDomain, dir / "ig", 9), (dir / "ig.log").string());
    Fly(host, 5.5, 1.5);
    EXPECT_EQ(ig.Stop(SIGINT, kStopWait_s), 0) << ig.Log();
    EXPECT_EQ(node->Stop(SIGINT, kStopWait_s), 0) << node->Log();
    const Csv late = ReadCsv(dir / "ig" / "hose_points.csv");
    EXPECT_GT(late.rows.size(), 0u) << "no HoseModel reached the late joiner: " << ig.Log();
    frames_after_restart = ReadCsv(dir / "ig" / "hose_state.csv").rows.size();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();
  EXPECT_GT(frames_after_restart, 0u);
  // the recorder, up all along, saw both nodes: frames start over at the second one, and it got
  // the second node's HoseModel too (its counter names two models)
  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u);
  ExpectEveryNumberFinite(states);
  std::size_t restarts = 0;
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    if (states.U(r, "frame") < states.U(r - 1, "frame")) ++restarts;
  }
  EXPECT_EQ(restarts, 1u);
  EXPECT_NE(recorder.Log().find("2 HoseModel"), std::string::npos) << recorder.Log();
}

TEST(Faults, OneOfTwoReceiversVanishesMidApproachAndTheNodeFollowsTheOther) {
  const int kDomain = TestDomain(66);
  const auto dir = ScratchDir("receiver_gone");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {"node.receiver_ids=[2, 3]"}),
                    (dir / "node.log").string());
  constexpr double kNear_m = 40.0;  // receiver 3 behind the tanker [m]
  constexpr double kFar_m = 80.0;   // receiver 2 [m]
  {
    Host host(kDomain);
    Host near(kDomain);  // the near receiver's own host, which goes away
    auto receiver = [](std::uint32_t id, double t, std::uint64_t seq, double behind_m) {
      node::AircraftSample s = LevelTanker(t, seq, id);
      s.role = node::AircraftRole::kReceiver;
      s.p_WB.x() -= behind_m;
      s.p_WB.z() += 0.5 * behind_m;  // below the tanker (NED: z down)
      return s;
    };
    const auto start = std::chrono::steady_clock::now();
    const auto n = static_cast<int>(5.0 * kHostRate_hz);
    for (int k = 0; k < n; ++k) {
      const double t = k / kHostRate_hz;
      const auto seq = static_cast<std::uint64_t>(k) + 1;
      host.Write(LevelTanker(t, seq));
      host.Write(receiver(2, t, seq, kFar_m));
      if (k < n / 2) near.Write(receiver(3, t, seq, kNear_m));  // gone halfway
      std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kHostRate_hz));
    }
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectFramesConsecutive(states);
  ExpectEveryNumberFinite(states);
  // receivers followed, run-length collapsed: the near one, then the far one for good
  std::vector<unsigned long long> followed;
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    EXPECT_EQ(states.U(r, "status"), kRunning) << "row " << r;
    const auto id = states.U(r, "receiver_id");
    if (followed.empty() || followed.back() != id) followed.push_back(id);
  }
  ASSERT_GE(followed.size(), 2u);
  EXPECT_EQ(followed[followed.size() - 2], 3u);
  EXPECT_EQ(followed.back(), 2u);
}

TEST(Faults, AnIntrudersBurstOnTheTankersIdAndCommandSpamAtOneKilohertzChangeNothing) {
  const int kDomain = TestDomain(67);
  const auto dir = ScratchDir("burst");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {}), (dir / "node.log").string());
  constexpr double kBurstRate_hz = 1e4;
  constexpr double kSpamRate_hz = 1e3;
  constexpr double kBurst_s = 1.0;
  constexpr std::uint64_t kIntruderSequence = 1'000'000;  // far above the real host's
  const auto kHose = static_cast<std::uint32_t>(LoadConfig(DefaultConfigPath()).node.hose_id);
  std::uint64_t spam_sent = 0;
  {
    Host host(kDomain);
    std::atomic<bool> flying{true};
    std::thread fly([&] {
      double t = 0.0;
      while (flying.load()) {
        Fly(host, t, 0.5);
        t += 0.5;
      }
    });
    std::this_thread::sleep_for(std::chrono::seconds(2));
    Host intruder(kDomain);  // another participant: another writer on the tanker's id
    std::thread burst([&] {
      const auto start = std::chrono::steady_clock::now();
      const auto n = static_cast<int>(kBurstRate_hz * kBurst_s);
      for (int k = 0; k < n; ++k) {
        node::AircraftSample s = LevelTanker(100.0 + k / kBurstRate_hz,
                                             kIntruderSequence + static_cast<std::uint64_t>(k));
        s.p_WB.y() += 30.0;
        intruder.Write(s);
        if (k % 10 == 9) {
          std::this_thread::sleep_until(start +
                                        std::chrono::duration<double>((k + 1) / kBurstRate_hz));
        }
      }
    });
    // SimControl at 1 kHz from a third participant: hostile parameter texts and bad lengths
    node::Participant operator_station(node::DefaultQosProfileFile(), kDomain);
    auto* control = operator_station.CreateWriter(
        operator_station.GetTopic(node::kTopicSimControl,
                                  fdds::TypeSupport(new ::aar::SimControlPubSubType)),
        "sim_control_writer");
    const std::vector<std::string> texts = {
        "node.rate_hz=1", "receiver.flow_table=/dev/zero", "hose.length_m=1e9",
        "hose.normal_drag_coefficient=nan;hose.normal_drag_coefficient=1", std::string(126, 'x')};
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < static_cast<int>(kSpamRate_hz * kBurst_s); ++k) {
      ::aar::SimControl c;
      c.hose_id(kHose);
      c.sequence_number(static_cast<std::uint64_t>(node::WallClockNowNs()));
      if (k % 2 == 0) {
        c.command(::aar::CMD_LOAD_PARAMETERS);
        std::snprintf(c.parameter_set().data(), c.parameter_set().size(), "%s",
                      texts[static_cast<std::size_t>(k / 2) % texts.size()].c_str());
      } else {
        c.command(::aar::CMD_SET_HOSE_EXTENSION);
        c.hose_length_m(k % 4 == 1 ? -1.0 : 1e9);
      }
      control->write(&c);
      ++spam_sent;
      std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kSpamRate_hz));
    }
    burst.join();
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // calm, reported
    flying.store(false);
    fly.join();
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectFramesConsecutive(states);
  ExpectEveryNumberFinite(states);
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    EXPECT_EQ(states.U(r, "status"), kRunning) << "row " << r;
    ASSERT_LT(states.U(r, "tanker_sequence"), kIntruderSequence) << "followed the intruder";
    ASSERT_EQ(states.U(r, "model_revision"), 1u) << "a parameter load got through, row " << r;
  }
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 0u);
  const std::size_t last = health.rows.size() - 1;
  EXPECT_GE(health.U(last, "second_writer_samples"), 1u);
  EXPECT_LE(health.U(last, "second_writer_samples"),
            static_cast<unsigned long long>(kBurstRate_hz * kBurst_s));
  EXPECT_EQ(health.U(last, "host_restarts"), 0u);
  EXPECT_EQ(health.U(last, "commands_accepted"), 0u);
  EXPECT_GE(health.U(last, "commands_rejected"), 1u);
  EXPECT_LE(health.U(last, "commands_rejected"), spam_sent);
  RecordProperty("second_writer_samples", std::to_string(health.U(last, "second_writer_samples")));
  RecordProperty("commands_rejected", std::to_string(health.U(last, "commands_rejected")));
  RecordProperty("overruns", std::to_string(health.U(last, "overruns")));
}

TEST(Faults, ACpuHogAtNormalPriorityIsCountedAndTheNodeRecovers) {
  const int kDomain = TestDomain(68);
  const auto dir = ScratchDir("hog");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {}), (dir / "node.log").string());
  // one busy thread per CPU and one more, at the node's (normal) priority, for 2 s
  const unsigned kHogs = std::max(2u, std::thread::hardware_concurrency()) + 1;
  constexpr double kHog_s = 2.0;
  std::int64_t hog_end_ns = 0;
  {
    Host host(kDomain);
    Fly(host, 0.0, 2.0);
    std::atomic<bool> hogging{true};
    std::vector<std::thread> hogs;
    for (unsigned i = 0; i < kHogs; ++i) {
      hogs.emplace_back([&] {
        volatile double x = 1.0;
        while (hogging.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
    }
    Fly(host, 2.0, kHog_s);
    hogging.store(false);
    for (std::thread& h : hogs) h.join();
    hog_end_ns = node::WallClockNowNs();
    Fly(host, 2.0 + kHog_s, 2.5);
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectEveryNumberFinite(states);
  // the node may fall behind (HOLD when the host's samples come late) but never faults, and it
  // runs again after the hog: the last second is running
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    EXPECT_LE(states.U(r, "status"), kFrozen) << "row " << r;
  }
  std::size_t after = 0;
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    if (states.D(r, "receive_time_ns") > static_cast<double>(hog_end_ns) + 1.0e9) ++after;
    if (states.D(r, "receive_time_ns") > static_cast<double>(hog_end_ns) + 1.0e9) {
      EXPECT_EQ(states.U(r, "status"), kRunning) << "row " << r;
    }
  }
  EXPECT_GT(after, 0u);
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 2u);
  const std::size_t last = health.rows.size() - 1;
  EXPECT_EQ(health.U(last, "status"), kRunning);
  EXPECT_GE(health.U(last, "overruns"), health.U(last, "work_overruns"));
  RecordProperty("overruns", std::to_string(health.U(last, "overruns")));
  RecordProperty("work_overruns", std::to_string(health.U(last, "work_overruns")));
  RecordProperty("skipped_slots", std::to_string(health.U(last, "skipped_slots")));
}

TEST(Faults, ACpuHogAtTheLoopsPriorityOnItsCpuIsCountedAndTheNodeRecovers) {
  // the loop at SCHED_FIFO on CPU 1, and a busy thread of this process at the same priority on
  // the same CPU: FIFO does not share a CPU between equal priorities, so the loop waits until
  // the hog ends; kept short, as it takes that CPU from every other program for as long
  constexpr int kPriority = 20;
  constexpr int kCpu = 1;
  constexpr double kHog_s = 0.3;
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "needs a second CPU";
  {
    // the hog's own scheduler settings must be allowed here, or the test shows nothing
    sched_param probe{};
    probe.sched_priority = kPriority;
    std::thread t([&] {
      if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &probe) != 0) probe.sched_priority = 0;
    });
    t.join();
    if (probe.sched_priority == 0) GTEST_SKIP() << "SCHED_FIFO not permitted";
  }
  const int kDomain = TestDomain(70);
  const auto dir = ScratchDir("fifo_hog");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {"node.realtime.priority=" + std::to_string(kPriority),
                                          "node.realtime.cpu=" + std::to_string(kCpu)}),
                    (dir / "node.log").string());
  std::int64_t hog_start_ns = 0;
  std::int64_t hog_end_ns = 0;
  {
    Host host(kDomain);
    Fly(host, 0.0, 2.5);
    std::thread hog([&] {
      sched_param param{};
      param.sched_priority = kPriority;
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(kCpu, &set);
      pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
      hog_start_ns = node::WallClockNowNs();
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kHog_s);
      while (std::chrono::steady_clock::now() < end) {
      }
      hog_end_ns = node::WallClockNowNs();
    });
    Fly(host, 2.5, 1.0);
    hog.join();
    Fly(host, 3.5, 2.5);
    EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  }
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0);
  EXPECT_EQ(node.Log().find("SCHED_FIFO"), std::string::npos) << node.Log();

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GE(states.rows.size(), 100u) << node.Log();
  ExpectEveryNumberFinite(states);
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 2u);
  const unsigned long long overruns_before = CounterBefore(health, "overruns", hog_start_ns);
  const unsigned long long skipped_before = CounterBefore(health, "skipped_slots", hog_start_ns);
  const std::size_t last = health.rows.size() - 1;
  ASSERT_GT(health.D(last, "receive_time_ns"), static_cast<double>(hog_end_ns) + 1e9);
  // the loop woke late at least once, and skipped the slots it lost rather than bursting: at
  // 100 Hz a 0.3 s hog takes 30 slots; at least a third of them counted allows for the hog
  // starting between two frames and the kernel's RT throttling giving the CPU back early
  const unsigned long long skipped = health.U(last, "skipped_slots") - skipped_before;
  EXPECT_GE(health.U(last, "overruns") - overruns_before, 1u);
  EXPECT_GE(skipped, 10u);
  // and it recovered: running, the last second of HoseStates running
  EXPECT_EQ(health.U(last, "status"), kRunning);
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    if (states.D(r, "receive_time_ns") > static_cast<double>(hog_end_ns) + 1.0e9) {
      EXPECT_EQ(states.U(r, "status"), kRunning) << "row " << r;
    }
  }
  RecordProperty("overruns_during_hog",
                 std::to_string(health.U(last, "overruns") - overruns_before));
  RecordProperty("skipped_slots_during_hog", std::to_string(skipped));
}

}  // namespace
}  // namespace aar::test::e2e
