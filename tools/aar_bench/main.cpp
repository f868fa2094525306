/// \file
/// aar_bench: latency and jitter of the node's real-time path on this machine (DESIGN.md §9).
/// Reports, never asserts.
///   wakeup   --rate-hz R --seconds S [--fifo P] [--cpu N]: wake-up latency of the loop's
///            clock_nanosleep schedule and the simulator's step compute time, percentiles p50,
///            p99, p99.9 and max, next to cyclictest run at the same time with the same settings.
///   pingpong --seconds S: a bare Fast DDS round trip of the node's sample sizes (AircraftState
///            out, HoseState back) between two processes, one-way = round trip / 2.
///   latency  --config FILE [--set K=V]... --seconds S [--secure]: the node's lock-step path
///            (AircraftState and FrameTick written -> that frame's HoseState received, node in a
///            child process) next to the bare ping-pong, with the loopback profile and with
///            the peer's shared-memory transport removed (both carry the samples over UDP on
///            127.0.0.1: the profile's user-data locators), all in the same run; with --secure
///            also both with the loopback profile and DDS-Security on (the files of
///            node.security.directory).
///   soak     --config FILE --scenario FILE --minutes M: aar_node free-running at 500 Hz with
///            aar_player as its host and aar_recorder beside it; the node's RSS (/proc) after a
///            warm-up, HoseStates lost or reordered on loopback, the node's overruns next to
///            cyclictest at the same period, and each lost frame checked against the recorder's
///            log. Exit code 1 when the node did not stop cleanly, its RSS grew more than 1 %
///            after the warm-up, a HoseState reached neither reader or came out of order, or
///            either reader lost more than 0.1 % inside itself.
///   echo     (internal) the other side of pingpong.
/// Exit codes: 0 ok, 1 a soak's pass mark missed, 2 bad input.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "node/app/stop_signal.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "node/rt/latency_histogram.hpp"
#include "node/rt/periodic_schedule.hpp"
#include "node/rt/realtime_os.hpp"
#include "tools/aar_bench/frame_tally.hpp"

namespace {
namespace fdds = eprosima::fastdds::dds;
using aar::node::LatencyHistogram;

void PrintRow(const char* what, const LatencyHistogram& h) {
  std::printf(
      "%-42s %9llu %9.1f %9.1f %9.1f %9.1f\n", what, static_cast<unsigned long long>(h.count()),
      1e-3 * static_cast<double>(h.Percentile(0.5)), 1e-3 * static_cast<double>(h.Percentile(0.99)),
      1e-3 * static_cast<double>(h.Percentile(0.999)), 1e-3 * static_cast<double>(h.max()));
}

void PrintHeader() {
  std::printf("%-42s %9s %9s %9s %9s %9s\n", "[us]", "samples", "p50", "p99", "p99.9", "max");
}

/// Wake-ups later than this count as a stall of the machine (a whole frame or more lost) [ns].
constexpr std::int64_t kStallNs = 10'000'000;

/// Percentiles of a cyclictest histogram (1 us buckets) read from its stdout. Wake-ups later
/// than the histogram's range are counted by cyclictest as overflows and enter here at its
/// reported maximum, so the tail is not lost.
struct CyclictestResult {
  bool ok = false;
  LatencyHistogram h;
  unsigned long long stalls = 0;       ///< wake-ups later than kStallNs [-]
  unsigned long long over_period = 0;  ///< wake-ups later than the period given [-]
};

CyclictestResult ParseCyclictest(const std::string& text, std::int64_t period_ns = kStallNs) {
  CyclictestResult r;
  unsigned long long overflows = 0;
  unsigned long long max_us = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string line =
        text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::sscanf(line.c_str(), "# Histogram Overflows: %llu", &overflows);
      std::sscanf(line.c_str(), "# Max Latencies: %llu", &max_us);
      continue;
    }
    unsigned long long us = 0;
    unsigned long long count = 0;
    if (std::sscanf(line.c_str(), "%llu %llu", &us, &count) == 2) {
      for (unsigned long long i = 0; i < count; ++i)
        r.h.Record(static_cast<std::int64_t>(us) * 1000);
      if (static_cast<std::int64_t>(us) * 1000 > kStallNs) r.stalls += count;
      if (static_cast<std::int64_t>(us) * 1000 > period_ns) r.over_period += count;
      r.ok = true;
    }
  }
  for (unsigned long long i = 0; i < overflows; ++i)
    r.h.Record(static_cast<std::int64_t>(max_us) * 1000);
  r.stalls += overflows;
  r.over_period += overflows;
  return r;
}

/// Range of cyclictest's histogram [us]; later wake-ups are overflows.
constexpr long long kCyclictestRangeUs = 200000;

/// What cyclictest run as `cmd` wrote to stdout ("" when it failed or is not installed).
std::string CyclictestOutput(const std::vector<std::string>& cmd) {
  std::string path = (std::filesystem::temp_directory_path() / "aar_cyclictest_XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) return "";
  const int status = aar::cli::RunProgram(cmd, fd);
  close(fd);
  std::string out;
  if (status == 0) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    out = text.str();
  }
  std::remove(path.c_str());
  return out;
}

int Wakeup(double rate_hz, double seconds, int fifo, int cpu, const std::string& config_path) {
  // cyclictest in the background with the same interval, priority and CPU (an argument vector,
  // no shell; its output goes to a private temporary file)
  const auto interval_us = static_cast<long long>(1e6 / rate_hz);
  std::vector<std::string> cmd = {"cyclictest",
                                  "-q",
                                  "-m",
                                  "-D",
                                  std::to_string(static_cast<int>(seconds)),
                                  "-i",
                                  std::to_string(interval_us),
                                  "-h",
                                  std::to_string(kCyclictestRangeUs)};
  if (fifo > 0) cmd.insert(cmd.end(), {"-p", std::to_string(fifo)});
  if (cpu >= 0) cmd.insert(cmd.end(), {"-a", std::to_string(cpu)});
  std::string cyclic_text;
  std::thread cyclic([&] { cyclic_text = CyclictestOutput(cmd); });

  // the loop's schedule with the simulator's step as its work
  std::unique_ptr<aar::ModalSimulator> sim;
  aar::Config config;
  if (!config_path.empty()) {
    config = aar::LoadConfig(config_path);
    sim = std::make_unique<aar::ModalSimulator>(aar::HoseSimParamsFromConfig(config));
  }
  LatencyHistogram wake;
  LatencyHistogram compute;
  unsigned long long stalls = 0;
  std::thread loop([&] {
    aar::RealtimeConfig rt;
    rt.lock_memory = true;
    rt.priority = fifo;
    rt.cpu = cpu;
    const aar::node::RealtimeReport report = aar::node::ApplyRealtime(rt);
    if (!report.warnings.empty()) std::fprintf(stderr, "aar_bench: %s\n", report.warnings.c_str());
    aar::SimInputs in;
    in.tanker.v_WB = aar::Vec3(config.flight.true_airspeed_mps, 0.0, 0.0);
    in.tanker.true_airspeed_mps = config.flight.true_airspeed_mps;
    in.tanker.pressure_altitude_m = config.flight.altitude_m;
    in.tanker.p_WB = aar::Vec3(0.0, 0.0, -config.flight.altitude_m);
    const auto period = static_cast<std::int64_t>(1e9 / rate_hz);
    aar::node::PeriodicSchedule schedule(period);
    schedule.Start(aar::node::MonotonicNowNs() + period);
    const auto n = static_cast<long long>(seconds * rate_hz);
    for (long long k = 0; k < n; ++k) {
      const std::int64_t late = aar::node::SleepUntil(schedule.deadline());
      wake.Record(late);
      if (late > kStallNs) ++stalls;
      const std::int64_t t0 = aar::node::MonotonicNowNs();
      if (sim) {
        in.tanker.p_WB.x() = config.flight.true_airspeed_mps * static_cast<double>(k) / rate_hz;
        sim->Step(in);
      }
      compute.Record(aar::node::MonotonicNowNs() - t0);
      schedule.Advance(aar::node::MonotonicNowNs());
    }
  });
  loop.join();
  cyclic.join();

  std::printf("rate %.0f Hz, %.0f s, SCHED_FIFO %s, CPU %s\n", rate_hz, seconds,
              fifo > 0 ? std::to_string(fifo).c_str() : "off",
              cpu >= 0 ? std::to_string(cpu).c_str() : "any");
  PrintHeader();
  PrintRow("aar loop wake-up latency", wake);
  if (sim) PrintRow("aar simulator step compute", compute);
  const CyclictestResult c = ParseCyclictest(cyclic_text);
  if (c.ok) {
    PrintRow("cyclictest latency (same time)", c.h);
  } else {
    std::printf("cyclictest: no histogram (not installed or not permitted)\n");
  }
  // a stall seen by both threads at independent times is the machine (the hypervisor
  // descheduling a vCPU), not the loop
  std::printf("wake-ups later than %lld ms: aar loop %llu, cyclictest %llu\n",
              static_cast<long long>(kStallNs / 1'000'000), stalls, c.ok ? c.stalls : 0ULL);
  return aar::kExitOk;
}

// pingpong: AircraftState on bench/Ping, HoseState on bench/Pong, node profiles, other process
constexpr const char* kPing = "aar_bench/Ping";
constexpr const char* kPong = "aar_bench/Pong";

// The security of one side of a measurement: off when `directory` is empty.
aar::node::SecurityFiles Identity(const std::string& directory, const char* identity) {
  if (directory.empty()) return {};
  aar::SecurityConfig security;
  security.enabled = true;
  security.directory = directory;
  return aar::node::SecurityFilesFor(security, identity);
}

int Echo(int domain, const std::string& profile, const std::string& security_dir,
         const std::atomic<bool>& stop) {
  aar::node::Participant p(profile, domain, Identity(security_dir, aar::node::kIdentityNode));
  auto* reader =
      p.CreateReader(p.GetTopic(kPing, fdds::TypeSupport(new aar::AircraftStatePubSubType)),
                     "aircraft_state_reader");
  auto* writer = p.CreateWriter(p.GetTopic(kPong, fdds::TypeSupport(new aar::HoseStatePubSubType)),
                                "hose_state_writer");
  aar::AircraftState ping;
  auto pong = std::make_unique<aar::HoseState>();
  fdds::SampleInfo info;
  while (!stop.load()) {
    if (reader->take_next_sample(&ping, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      pong->frame(ping.sequence_number());
      writer->write(pong.get());
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  }
  return aar::kExitOk;
}

/// A child process, stopped (SIGTERM, then waited for) when this object goes.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv) {
    // the argument vector is built before the fork: a child of a process with DDS threads may
    // only exec (another thread may hold the allocator's lock)
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() { (void)Stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// The child's process id (-1 when fork failed).
  [[nodiscard]] pid_t pid() const { return pid_; }

  /// Sends SIGTERM and waits; returns the exit code (128 + signal when killed), -1 once stopped.
  int Stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
};

/// Waits (at most 10 s) until `writer` and `reader` have matched a peer.
void WaitForMatch(fdds::DataWriter* writer, fdds::DataReader* reader) {
  for (int i = 0; i < 1000; ++i) {
    fdds::PublicationMatchedStatus w;
    writer->get_publication_matched_status(w);
    fdds::SubscriptionMatchedStatus r;
    reader->get_subscription_matched_status(r);
    if (w.current_count > 0 && r.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the rest of discovery
}

/// Latencies of one measurement and the samples that never came back.
struct LatencyResult {
  LatencyHistogram h;        ///< request written -> reply received [ns]
  LatencyHistogram one_way;  ///< half of it (ping-pong only) [ns]
  std::uint64_t lost = 0;    ///< replies that never came [-]
};

constexpr std::int64_t kReplyWaitNs = 100'000'000;  // a reply later than this is lost [ns]

// a bare round trip of the node's sample sizes: AircraftState out, HoseState back, one way =
// round trip / 2; secure (the host's and the node's identities) when `security_dir` is given
LatencyResult PingPong(double seconds, int domain, const std::string& profile, const char* self,
                       const std::string& security_dir) {
  std::vector<std::string> echo_argv = {
      self, "echo", "--domain", std::to_string(domain), "--qos-profile", profile};
  if (!security_dir.empty()) {
    echo_argv.push_back("--security-dir");
    echo_argv.push_back(security_dir);
  }
  Child echo(echo_argv);
  aar::node::Participant p("", domain, Identity(security_dir, aar::node::kIdentityHost));
  auto* writer =
      p.CreateWriter(p.GetTopic(kPing, fdds::TypeSupport(new aar::AircraftStatePubSubType)),
                     "aircraft_state_writer");
  auto* reader = p.CreateReader(p.GetTopic(kPong, fdds::TypeSupport(new aar::HoseStatePubSubType)),
                                "hose_state_reader");
  WaitForMatch(writer, reader);
  aar::AircraftState ping;
  auto pong = std::make_unique<aar::HoseState>();
  fdds::SampleInfo info;
  LatencyResult r;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::uint64_t seq = 1; std::chrono::steady_clock::now() < end; ++seq) {
    ping.sequence_number(seq);
    const std::int64_t t0 = aar::node::MonotonicNowNs();
    writer->write(&ping);
    bool got = false;
    while (aar::node::MonotonicNowNs() - t0 < kReplyWaitNs) {
      if (reader->take_next_sample(pong.get(), &info) == ReturnCode_t::RETCODE_OK &&
          info.valid_data && pong->frame() == seq) {
        got = true;
        break;
      }
    }
    if (got) {
      const std::int64_t round_trip = aar::node::MonotonicNowNs() - t0;
      r.h.Record(round_trip);
      r.one_way.Record(round_trip / 2);
    } else {
      ++r.lost;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return r;
}

// the node's own path in lock-step: an AircraftState and its FrameTick written, the HoseState
// of that frame received (the node's input conditioning, step and publisher thread included);
// secure when `security_dir` is given
LatencyResult LockstepEndToEnd(double seconds, int domain, const std::string& profile,
                               const std::string& node_exe, const aar::cli::ConfigOptions& options,
                               const std::string& security_dir) {
  const aar::Config config = aar::cli::Load(options);
  std::vector<std::string> node_argv = {node_exe, "--config", options.path, "--quiet"};
  for (const std::string& set : options.sets) {
    node_argv.push_back("--set");
    node_argv.push_back(set);
  }
  for (const std::string& set :
       {std::string("node.timing=lockstep"), "node.domain_id=" + std::to_string(domain),
        "node.qos_profile=" + profile,
        std::string("node.security.enabled=") + (security_dir.empty() ? "false" : "true"),
        std::string("node.security.identity=") + aar::node::kIdentityNode}) {
    node_argv.push_back("--set");
    node_argv.push_back(set);
  }
  if (!security_dir.empty()) {
    node_argv.push_back("--set");
    node_argv.push_back("node.security.directory=" + security_dir);
  }
  Child node(node_argv);
  aar::node::Participant p("", domain, Identity(security_dir, aar::node::kIdentityHost));
  auto* state_writer =
      p.CreateWriter(p.GetTopic(aar::node::kTopicAircraftState,
                                fdds::TypeSupport(new aar::AircraftStatePubSubType)),
                     "aircraft_state_writer");
  auto* tick_writer = p.CreateWriter(
      p.GetTopic(aar::node::kTopicFrameTick, fdds::TypeSupport(new aar::FrameTickPubSubType)),
      "frame_tick_writer");
  auto* hose_reader = p.CreateReader(
      p.GetTopic(aar::node::kTopicHoseState, fdds::TypeSupport(new aar::HoseStatePubSubType)),
      "hose_state_reader");
  WaitForMatch(state_writer, hose_reader);
  WaitForMatch(tick_writer, hose_reader);
  const aar::SimInputs level = aar::SteadyFlightInputs(FlightConditionFromConfig(config));
  const double dt = 1.0 / config.node.rate_hz;
  aar::AircraftState state;
  aar::FrameTick tick;
  auto hose = std::make_unique<aar::HoseState>();
  fdds::SampleInfo info;
  LatencyResult r;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::uint64_t k = 0; std::chrono::steady_clock::now() < end; ++k) {
    const double t = static_cast<double>(k) * dt;
    aar::AircraftKinematics tanker = level.tanker;
    tanker.p_WB += tanker.v_WB * t;
    aar::node::ToAircraftState(
        aar::node::SampleFromKinematics(tanker, static_cast<std::uint32_t>(config.node.tanker_id),
                                        aar::node::AircraftRole::kTanker, t, k + 1),
        state);
    tick.frame(k);
    tick.sim_time_s(t);
    const std::int64_t t0 = aar::node::MonotonicNowNs();
    state_writer->write(&state);
    tick_writer->write(&tick);
    bool got = false;
    while (aar::node::MonotonicNowNs() - t0 < kReplyWaitNs) {
      if (hose_reader->take_next_sample(hose.get(), &info) == ReturnCode_t::RETCODE_OK &&
          info.valid_data && hose->tanker_sequence() == k + 1) {
        got = true;
        break;
      }
    }
    if (got) {
      r.h.Record(aar::node::MonotonicNowNs() - t0);
    } else {
      ++r.lost;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return r;
}

// the loopback profile without its shared-memory transport: UDP on 127.0.0.1 only. The peer
// process (echo, node) takes it; this process keeps the loopback profile (one set of profile
// names per process), and with a peer that offers no shared memory nothing can go over it.
std::string UdpOnlyProfile(const std::string& loopback) {
  std::ifstream in(loopback);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string shm = "<transport_id>aar_shm</transport_id>";
  const std::size_t users = xml.find("<userTransports>");
  const std::size_t at = users == std::string::npos ? users : xml.find(shm, users);
  if (at == std::string::npos) {
    throw aar::InputError(loopback + ": no shared-memory transport in its participant profile");
  }
  xml.erase(at, shm.size());
  const auto path = std::filesystem::temp_directory_path() /
                    ("aar_bench_udp_" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

// `secure`: also both measurements with the loopback profile and DDS-Security on, the files of the
// configuration's node.security.directory (the host's and the node's identities)
int Latency(double seconds, int domain, const aar::cli::ConfigOptions& options, bool secure,
            const std::string& node_exe, const char* self) {
  std::string security_dir;
  if (secure) {
    security_dir = aar::cli::Load(options).node.security.directory;
    if (security_dir.empty()) {
      throw aar::InputError(
          "--secure: node.security.directory is empty (make the files with "
          "tools/make_security.sh DIR, then --set node.security.directory=DIR)");
    }
  }
  const std::string shm_profile = aar::node::DefaultQosProfileFile();
  const std::string udp_profile = UdpOnlyProfile(shm_profile);
  struct Path {
    std::string what;
    std::string profile;
    std::string security_dir;
  };
  std::vector<Path> paths = {{"loopback profile", shm_profile, ""},
                             {"SHM transport removed", udp_profile, ""}};
  if (secure) paths.push_back({"loopback profile, DDS-Security", shm_profile, security_dir});
  struct Row {
    std::string what;
    LatencyResult r;
  };
  std::vector<Row> rows;
  for (const Path& path : paths) {
    std::fprintf(stderr, "aar_bench: %s: ping-pong %.0f s, then the node in lock-step %.0f s\n",
                 path.what.c_str(), seconds, seconds);
    rows.push_back({path.what + ": bare ping-pong",
                    PingPong(seconds, domain, path.profile, self, path.security_dir)});
    rows.push_back(
        {path.what + ": node, lock-step",
         LockstepEndToEnd(seconds, domain, path.profile, node_exe, options, path.security_dir)});
  }
  std::filesystem::remove(udp_profile);
  // every row is a round trip through another process: AircraftState out, HoseState back
  std::printf("AircraftState written -> HoseState received, two processes, same run\n");
  PrintHeader();
  for (const Row& row : rows) PrintRow(row.what.c_str(), row.r.h);
  for (const Row& row : rows) {
    if (row.r.lost > 0) {
      std::printf("%s: %llu replies later than %lld ms (lost)\n", row.what.c_str(),
                  static_cast<unsigned long long>(row.r.lost),
                  static_cast<long long>(kReplyWaitNs / 1'000'000));
    }
  }
  return aar::kExitOk;
}

// soak: the node free-running at kSoakRate_hz with aar_player as its host and aar_recorder
// beside it, for minutes; the node's RSS, the HoseState stream this process and the recorder
// receive, the node's own counters and cyclictest at the same period.
constexpr double kSoakRate_hz = 500.0;
constexpr double kSoakMaxRssGrowth = 0.01;  // the pass mark: <= 1 % RSS growth after warm-up [-]
constexpr double kSoakWarmup_s = 15.0;      // at least this long, or a tenth of the run [s]
// the pass mark of a loss inside one reader process (the other received the frame) [-]: a
// process held off the CPU longer than its 64-frame history while the machine stalls loses a
// few frames of a best-effort stream; a reader that cannot keep up loses far more
constexpr double kSoakMaxReaderLoss = 1e-3;

/// Resident set size of process `pid` from /proc/<pid>/status [kB]; -1 when unreadable.
long long ResidentKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    long long kb = 0;
    if (std::sscanf(line.c_str(), "VmRSS: %lld kB", &kb) == 1) return kb;
  }
  return -1;
}

/// HoseState frames as they arrive (a Fast DDS listener thread) in a FrameTally; Tally() is a
/// copy for the reading thread.
class FrameCounter : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    while (reader->take_next_sample(state_.get(), &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data) continue;
      const std::lock_guard<std::mutex> lock(mutex_);
      tally_.Add(state_->frame());
    }
  }

  /// What arrived so far.
  [[nodiscard]] aar::bench::FrameTally Tally() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return tally_;
  }

 private:
  std::unique_ptr<aar::HoseState> state_ = std::make_unique<aar::HoseState>();
  fdds::SampleInfo info_;
  mutable std::mutex mutex_;
  aar::bench::FrameTally tally_;
};

int Soak(double minutes, int domain, const aar::cli::ConfigOptions& options,
         const std::string& scenario, const std::string& node_exe, const std::string& player_exe,
         const std::string& recorder_exe, const std::atomic<bool>& stop) {
  const double seconds = 60.0 * minutes;
  const double warmup_s = std::max(kSoakWarmup_s, 0.1 * seconds);
  (void)aar::cli::Load(options);  // bad input before anything starts
  auto with_sets = [&](std::vector<std::string> argv, const std::vector<std::string>& more) {
    for (const std::string& set : options.sets) argv.insert(argv.end(), {"--set", set});
    for (const std::string& set : more) argv.insert(argv.end(), {"--set", set});
    return argv;
  };
  const std::string on_domain = "node.domain_id=" + std::to_string(domain);
  const std::string rate = std::to_string(kSoakRate_hz);
  const auto scratch =
      std::filesystem::temp_directory_path() / ("aar_bench_soak_" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  // cyclictest beside it, the node's period, as long as the measurement
  const auto period_ns = static_cast<std::int64_t>(1e9 / kSoakRate_hz);
  std::string cyclic_text;
  std::thread cyclic([&] {
    cyclic_text = CyclictestOutput(
        {"cyclictest", "-q", "-m", "-D", std::to_string(static_cast<long long>(seconds)), "-i",
         std::to_string(period_ns / 1000), "-h", std::to_string(kCyclictestRangeUs)});
  });
  aar::node::Participant p("", domain);
  FrameCounter counter;
  // a logger's history (64 frames), so that what is counted lost is lost on the way, not
  // overwritten in this reader while its thread waited for a core
  auto* hose_reader = p.CreateReader(
      p.GetTopic(aar::node::kTopicHoseState, fdds::TypeSupport(new aar::HoseStatePubSubType)),
      "hose_state_log_reader");
  hose_reader->set_listener(&counter);
  auto* health_reader = p.CreateReader(
      p.GetTopic(aar::node::kTopicNodeHealth, fdds::TypeSupport(new aar::NodeHealthPubSubType)),
      "node_health_reader");
  auto node = std::make_unique<Child>(with_sets(
      {node_exe, "--config", options.path, "--quiet"},
      {on_domain, "node.timing=free", "node.rate_hz=" + rate, "node.publish_rate_hz=" + rate}));
  auto recorder = std::make_unique<Child>(std::vector<std::string>{
      recorder_exe, "--out", (scratch / "recorder").string(), "--domain", std::to_string(domain)});
  auto player = std::make_unique<Child>(
      with_sets({player_exe, "--config", options.path, "--scenario", scenario, "--rate-hz", rate,
                 "--duration", std::to_string(seconds + 10.0)},
                {on_domain}));
  std::fprintf(stderr, "aar_bench: soak %.1f min at %.0f Hz (warm-up %.0f s), node pid %d\n",
               minutes, kSoakRate_hz, warmup_s, static_cast<int>(node->pid()));
  long long rss_warm = -1;
  long long rss_max = -1;
  long long rss_end = -1;
  aar::NodeHealth health;
  bool have_health = false;
  fdds::SampleInfo info;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (!stop.load() && elapsed() < seconds) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const long long rss = ResidentKb(node->pid());
    if (rss < 0) break;  // the node is gone
    if (elapsed() >= warmup_s) {
      if (rss_warm < 0) rss_warm = rss;
      rss_max = std::max(rss_max, rss);
    }
    rss_end = rss;
    while (health_reader->take_next_sample(&health, &info) == ReturnCode_t::RETCODE_OK) {
      have_health = have_health || info.valid_data;
    }
  }
  const double ran_s = elapsed();
  hose_reader->set_listener(nullptr);
  const int node_exit = node->Stop();
  player->Stop();
  recorder->Stop();
  cyclic.join();
  const aar::bench::FrameTally tally = counter.Tally();
  const aar::bench::ReaderLosses readers = aar::bench::CompareReaders(
      tally.gaps(), aar::bench::RecordedFrames(scratch / "recorder" / "hose_state.csv"),
      tally.first(), tally.last());
  std::filesystem::remove_all(scratch);
  double load = 0.0;
  std::ifstream("/proc/loadavg") >> load;

  const double growth =
      rss_warm > 0 ? static_cast<double>(rss_max - rss_warm) / static_cast<double>(rss_warm) : 0.0;
  std::printf(
      "soak: %.0f s of %.0f at %.0f Hz: aar_node, aar_player, aar_recorder (load average "
      "%.1f at the end)\n",
      ran_s, seconds, kSoakRate_hz, load);
  std::printf("node RSS [kB]: after warm-up %lld, max %lld, end %lld, growth %.3f %%\n", rss_warm,
              rss_max, rss_end, 100.0 * growth);
  std::printf(
      "HoseState on loopback (UDP 127.0.0.1 with the loopback profile): %llu received, %llu lost, "
      "%llu reordered (frames "
      "%llu to %llu)\n",
      static_cast<unsigned long long>(tally.received()),
      static_cast<unsigned long long>(tally.lost()),
      static_cast<unsigned long long>(tally.reordered()),
      static_cast<unsigned long long>(tally.first()),
      static_cast<unsigned long long>(tally.last()));
  std::printf(
      "the same frames at aar_recorder (another process): %llu logged, %llu lost; lost at both "
      "readers %llu\n",
      static_cast<unsigned long long>(readers.recorder_received),
      static_cast<unsigned long long>(readers.recorder_lost),
      static_cast<unsigned long long>(readers.lost_by_both));
  for (const aar::bench::FrameGap& g : tally.gaps()) {
    std::printf("  frames %llu to %llu missing at this reader\n",
                static_cast<unsigned long long>(g.first), static_cast<unsigned long long>(g.last));
  }
  if (have_health) {
    std::printf(
        "node: %llu frames, overruns %llu (own work %llu), skipped slots %llu, blocked "
        "frames %llu, HoseStates dropped %llu, compute p99 %.1f us\n",
        static_cast<unsigned long long>(health.frames()),
        static_cast<unsigned long long>(health.overruns()),
        static_cast<unsigned long long>(health.work_overruns()),
        static_cast<unsigned long long>(health.skipped_slots()),
        static_cast<unsigned long long>(health.blocked_frames()),
        static_cast<unsigned long long>(health.hose_states_dropped()), health.compute_p99_us());
  }
  const CyclictestResult c = ParseCyclictest(cyclic_text, period_ns);
  if (c.ok) {
    std::printf(
        "cyclictest, %lld us period, same time: %llu wake-ups, %llu later than a period, "
        "max %.0f us\n",
        static_cast<long long>(period_ns / 1000), static_cast<unsigned long long>(c.h.count()),
        c.over_period, 1e-3 * static_cast<double>(c.h.max()));
  } else {
    std::printf("cyclictest: no histogram (not installed or not permitted)\n");
  }
  // the pass marks: the node ran to the end and stopped cleanly, its memory stayed flat, it
  // delivered every frame (each reached at least one of the two reader
  // processes) in order, and neither reader lost more than a tenth of a percent inside itself
  const std::uint64_t window = tally.received() > 0 ? tally.last() - tally.first() + 1 : 0;
  const auto too_many = [&](std::uint64_t lost) {
    return static_cast<double>(lost) > kSoakMaxReaderLoss * static_cast<double>(window);
  };
  std::string failed;
  if (node_exit != 0) failed += " node exit " + std::to_string(node_exit) + ";";
  if (rss_warm < 0) failed += " the run ended before its warm-up;";
  if (growth > kSoakMaxRssGrowth) failed += " RSS grew more than 1 %;";
  if (tally.received() == 0) failed += " no HoseState received;";
  if (readers.lost_by_both > 0) failed += " HoseStates lost (reached neither reader);";
  if (too_many(tally.lost())) failed += " this reader lost more than 0.1 %;";
  if (too_many(readers.recorder_lost)) failed += " aar_recorder lost more than 0.1 %;";
  if (tally.reordered() > 0) failed += " HoseStates reordered;";
  if (!failed.empty()) {
    std::fprintf(stderr, "aar_bench: soak failed:%s\n", failed.c_str());
    return aar::kExitFailure;
  }
  return aar::kExitOk;
}

/// Program `name` beside this one when installed (bin/), else `built` (the build tree's).
std::string Beside(const char* name, const char* built) {
  std::error_code ec;
  const std::filesystem::path beside =
      std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / name;
  if (!ec && std::filesystem::exists(beside, ec)) return beside.string();
  return built;
}

/// aar_node beside this program when installed (bin/), else the build tree's.
std::string NodeExecutable() { return Beside("aar_node", AAR_NODE_EXE); }

}  // namespace

namespace {

int Main(int argc, char** argv) {
  const std::atomic<bool>& stop = aar::node::InstallStopSignals();
  CLI::App app{"aar_bench: latency and jitter of aar's real-time path", "aar_bench"};
  app.require_subcommand(1);
  double rate_hz = 1000.0;
  double seconds = 10.0;
  int fifo = 0;
  int cpu = -1;
  int domain = 90;
  std::string config;
  CLI::App* wakeup = app.add_subcommand("wakeup", "loop wake-up latency next to cyclictest");
  wakeup->add_option("--rate-hz", rate_hz, "loop rate")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(1.0, 20000.0));
  wakeup->add_option("--seconds", seconds, "duration")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(1.0, 3600.0));
  wakeup->add_option("--fifo", fifo, "SCHED_FIFO priority (0 = off)")->check(CLI::Range(0, 99));
  wakeup->add_option("--cpu", cpu, "pin to this CPU (-1 = no)")->check(CLI::Range(-1, 1023));
  wakeup->add_option("--config", config, "also step this configuration's simulator");
  std::string profile;
  std::string node_exe = NodeExecutable();
  CLI::App* pingpong =
      app.add_subcommand("pingpong", "bare Fast DDS ping-pong of the node's sizes");
  pingpong->add_option("--seconds", seconds, "duration")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(1.0, 3600.0));
  pingpong->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  pingpong->add_option("--qos-profile", profile, "Fast DDS XML profile (default: loopback)");
  CLI::App* latency = app.add_subcommand(
      "latency", "the node's lock-step path next to a bare ping-pong, two profiles, same run");
  latency->add_option("--seconds", seconds, "duration of each of the four measurements")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(1.0, 3600.0));
  latency->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  aar::cli::ConfigOptions latency_config;
  aar::cli::AddConfigOptions(*latency, latency_config);
  bool secure = false;
  latency->add_flag("--secure", secure, "also measure with DDS-Security (node.security.directory)");
  latency->add_option("--node", node_exe, "aar_node executable");
  CLI::App* soak = app.add_subcommand(
      "soak", "node + aar_player + aar_recorder at 500 Hz for minutes: RSS, lost frames, overruns");
  double minutes = 1.0;
  soak->add_option("--minutes", minutes, "duration of the soak")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(0.5, 1440.0));
  soak->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  aar::cli::ConfigOptions soak_config;
  aar::cli::AddConfigOptions(*soak, soak_config);
  std::string scenario;
  soak->add_option("--scenario", scenario, "the host's scenario (flown on straight after its end)")
      ->required();
  std::string player_exe = Beside("aar_player", AAR_PLAYER_EXE);
  std::string recorder_exe = Beside("aar_recorder", AAR_RECORDER_EXE);
  soak->add_option("--node", node_exe, "aar_node executable");
  CLI::App* echo = app.add_subcommand("echo", "the echo side of pingpong (internal)");
  echo->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  echo->add_option("--qos-profile", profile, "Fast DDS XML profile");
  std::string security_dir;
  echo->add_option("--security-dir", security_dir, "DDS-Security files (the node's identity)");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;
  return aar::RunGuarded("aar_bench", [&] {
    if (wakeup->parsed()) return Wakeup(rate_hz, seconds, fifo, cpu, config);
    if (pingpong->parsed()) {
      const std::string p = profile.empty() ? aar::node::DefaultQosProfileFile() : profile;
      const LatencyResult r = PingPong(seconds, domain, p, "/proc/self/exe", "");
      std::printf(
          "bare Fast DDS ping-pong, AircraftState -> HoseState, two processes, %s (%llu "
          "lost)\n",
          p.c_str(), static_cast<unsigned long long>(r.lost));
      PrintHeader();
      PrintRow("round trip", r.h);
      PrintRow("one way (round trip / 2)", r.one_way);
      return static_cast<int>(aar::kExitOk);
    }
    if (latency->parsed()) {
      return Latency(seconds, domain, latency_config, secure, node_exe, "/proc/self/exe");
    }
    if (soak->parsed()) {
      return Soak(minutes, domain, soak_config, scenario, node_exe, player_exe, recorder_exe, stop);
    }
    return Echo(domain, profile, security_dir, stop);
  });
}

}  // namespace

int main(int argc, char** argv) { return aar::RunProgramMain("aar_bench", Main, argc, argv); }
