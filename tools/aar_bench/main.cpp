/// \file
/// aar_bench: latency and jitter of the node's real-time path on this machine (DESIGN.md §9).
/// Reports, never asserts.
///   wakeup   --rate-hz R --seconds S [--fifo P] [--cpu N]: wake-up latency of the loop's
///            clock_nanosleep schedule and the simulator's step compute time, percentiles p50,
///            p99, p99.9 and max, next to cyclictest run at the same time with the same settings.
///   pingpong --seconds S: a bare Fast DDS round trip of the node's sample sizes (AircraftState
///            out, HoseState back) between two processes, one-way = round trip / 2.
///   latency  --config FILE --seconds S: the node's lock-step path (AircraftState and FrameTick
///            written -> that frame's HoseState received, node in a child process) next to the
///            bare ping-pong, over shared memory and over UDP loopback, all in the same run.
///   echo     (internal) the other side of pingpong.
/// Exit codes: 0 ok, 2 bad input.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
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
  unsigned long long stalls = 0;  ///< wake-ups later than kStallNs [-]
};

CyclictestResult ParseCyclictest(const std::string& text) {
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
      r.ok = true;
    }
  }
  for (unsigned long long i = 0; i < overflows; ++i)
    r.h.Record(static_cast<std::int64_t>(max_us) * 1000);
  r.stalls += overflows;
  return r;
}

/// Range of cyclictest's histogram [us]; later wake-ups are overflows.
constexpr long long kCyclictestRangeUs = 200000;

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
  std::thread cyclic([&] {
    std::string path = (std::filesystem::temp_directory_path() / "aar_cyclictest_XXXXXX").string();
    const int fd = mkstemp(path.data());
    if (fd < 0) return;
    const int status = aar::cli::RunProgram(cmd, fd);
    close(fd);
    if (status == 0) {
      std::ifstream in(path);
      std::stringstream text;
      text << in.rdbuf();
      cyclic_text = text.str();
    }
    std::remove(path.c_str());
  });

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

int Echo(int domain, const std::string& profile, const std::atomic<bool>& stop) {
  aar::node::Participant p(profile, domain);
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
    pid_ = fork();
    if (pid_ == 0) {
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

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
// round trip / 2
LatencyResult PingPong(double seconds, int domain, const std::string& profile, const char* self) {
  Child echo({self, "echo", "--domain", std::to_string(domain), "--qos-profile", profile});
  aar::node::Participant p("", domain);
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
// of that frame received (the node's input conditioning, step and publisher thread included)
LatencyResult LockstepEndToEnd(double seconds, int domain, const std::string& profile,
                               const std::string& node_exe, const std::string& config_path) {
  const aar::Config config = aar::LoadConfig(config_path);
  Child node({node_exe, "--config", config_path, "--quiet", "--set", "node.timing=lockstep",
              "--set", "node.domain_id=" + std::to_string(domain), "--set",
              "node.qos_profile=" + profile});
  aar::node::Participant p("", domain);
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
// names per process), and with a peer that offers no shared memory the traffic goes over UDP.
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

int Latency(double seconds, int domain, const std::string& config_path, const std::string& node_exe,
            const char* self) {
  const std::string shm_profile = aar::node::DefaultQosProfileFile();
  const std::string udp_profile = UdpOnlyProfile(shm_profile);
  struct Row {
    const char* what;
    LatencyResult r;
  };
  std::vector<Row> rows;
  for (const auto& [name, profile] :
       {std::pair<const char*, std::string>{"shared memory", shm_profile},
        std::pair<const char*, std::string>{"UDP loopback", udp_profile}}) {
    std::fprintf(stderr, "aar_bench: %s: ping-pong %.0f s, then the node in lock-step %.0f s\n",
                 name, seconds, seconds);
    rows.push_back({name, PingPong(seconds, domain, profile, self)});
    rows.push_back({name, LockstepEndToEnd(seconds, domain, profile, node_exe, config_path)});
  }
  std::filesystem::remove(udp_profile);
  // both rows are a round trip through another process: AircraftState out, HoseState back
  std::printf("AircraftState written -> HoseState received, two processes, same run\n");
  PrintHeader();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string label =
        std::string(rows[i].what) + (i % 2 == 0 ? ": bare ping-pong" : ": node, lock-step");
    PrintRow(label.c_str(), rows[i].r.h);
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].r.lost > 0) {
      std::printf("%s, %s: %llu replies later than %lld ms (lost)\n", rows[i].what,
                  i % 2 == 0 ? "ping-pong" : "node",
                  static_cast<unsigned long long>(rows[i].r.lost),
                  static_cast<long long>(kReplyWaitNs / 1'000'000));
    }
  }
  return aar::kExitOk;
}

/// aar_node beside this program when installed (bin/), else the build tree's.
std::string NodeExecutable() {
  std::error_code ec;
  const std::filesystem::path beside =
      std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "aar_node";
  if (!ec && std::filesystem::exists(beside, ec)) return beside.string();
  return AAR_NODE_EXE;
}

}  // namespace

int main(int argc, char** argv) {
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
  wakeup->add_option("--rate-hz", rate_hz, "loop rate")->check(CLI::Range(1.0, 20000.0));
  wakeup->add_option("--seconds", seconds, "duration")->check(CLI::Range(1.0, 3600.0));
  wakeup->add_option("--fifo", fifo, "SCHED_FIFO priority (0 = off)")->check(CLI::Range(0, 99));
  wakeup->add_option("--cpu", cpu, "pin to this CPU (-1 = no)")->check(CLI::Range(-1, 1023));
  wakeup->add_option("--config", config, "also step this configuration's simulator");
  std::string profile;
  std::string node_exe = NodeExecutable();
  CLI::App* pingpong =
      app.add_subcommand("pingpong", "bare Fast DDS ping-pong of the node's sizes");
  pingpong->add_option("--seconds", seconds, "duration")->check(CLI::Range(1.0, 3600.0));
  pingpong->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  pingpong->add_option("--qos-profile", profile, "Fast DDS XML profile (default: loopback)");
  CLI::App* latency = app.add_subcommand(
      "latency", "the node's lock-step path next to a bare ping-pong, SHM and UDP, same run");
  latency->add_option("--seconds", seconds, "duration of each of the four measurements")
      ->check(CLI::Range(1.0, 3600.0));
  latency->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  latency->add_option("--config", config, "the node's configuration")->required();
  latency->add_option("--node", node_exe, "aar_node executable");
  CLI::App* echo = app.add_subcommand("echo", "the echo side of pingpong (internal)");
  echo->add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  echo->add_option("--qos-profile", profile, "Fast DDS XML profile");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;
  return aar::RunGuarded("aar_bench", [&] {
    if (wakeup->parsed()) return Wakeup(rate_hz, seconds, fifo, cpu, config);
    if (pingpong->parsed()) {
      const std::string p = profile.empty() ? aar::node::DefaultQosProfileFile() : profile;
      const LatencyResult r = PingPong(seconds, domain, p, "/proc/self/exe");
      std::printf(
          "bare Fast DDS ping-pong, AircraftState -> HoseState, two processes, %s (%llu "
          "lost)\n",
          p.c_str(), static_cast<unsigned long long>(r.lost));
      PrintHeader();
      PrintRow("round trip", r.h);
      PrintRow("one way (round trip / 2)", r.one_way);
      return static_cast<int>(aar::kExitOk);
    }
    if (latency->parsed()) return Latency(seconds, domain, config, node_exe, "/proc/self/exe");
    return Echo(domain, profile, stop);
  });
}
