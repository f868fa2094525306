#include "node/app/node_app.hpp"

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <stop_token>
#include <thread>

#include "core/app/program.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "node/dds/node_io.hpp"
#include "node/loop/modal_host.hpp"
#include "node/loop/node_loop.hpp"
#include "node/player/scenario_player.hpp"
#include "node/rt/realtime_os.hpp"

namespace aar::node {
namespace {

constexpr auto kStatusInterval = std::chrono::milliseconds(250);

/// The coupling state of `o` for the status line: "free", "contact" or "coupled <receiver>".
const char* CouplingText(const SimOutputs& o, char* buffer, std::size_t size) {
  switch (o.coupling) {
    case CouplingState::kContact:
      return "contact";
    case CouplingState::kCoupled:
      std::snprintf(buffer, size, "coupled %u", static_cast<unsigned>(o.coupled_receiver_id));
      return buffer;
    case CouplingState::kFree:
      break;
  }
  return "free";
}

void PrintStatus(const PublishedView& v, const LoopCounters& c, bool final_line) {
  const SimOutputs& o = v.state.outputs;
  const DockingCounters& d = o.docking;
  char coupling[32];
  const std::uint64_t rejected = [&] {
    std::uint64_t n = 0;
    for (std::uint64_t r : v.health.rejected_by_reason) n += r;
    return n;
  }();
  std::fprintf(stderr,
               "\r t %7.2f s | basket trail %6.2f lat %+6.2f drop %6.2f m | %-7s | %-10s | "
               "contacts %llu captures %llu released %llu whip %llu missed %llu | compute p99 "
               "%7.1f us | overruns %llu | rejected %llu   %s",
               o.sim_time_s, -o.p_AD.x(), o.p_AD.y(), o.p_AD.z(),
               v.have_state ? NodeStatusName(v.state.status) : "waiting",
               CouplingText(o, coupling, sizeof coupling),
               static_cast<unsigned long long>(d.contacts),
               static_cast<unsigned long long>(d.captures),
               static_cast<unsigned long long>(d.disconnects) +
                   static_cast<unsigned long long>(d.breakaways),
               static_cast<unsigned long long>(d.whip_warnings),
               static_cast<unsigned long long>(d.missed_approaches), v.health.compute_p99_us,
               static_cast<unsigned long long>(c.overruns.load()),
               static_cast<unsigned long long>(rejected), final_line ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace

int RunNode(const Config& config, const NodeRunOptions& options, const std::atomic<bool>& stop) {
  std::unique_ptr<Scenario> scenario;
  if (options.demo) scenario = std::make_unique<Scenario>(LoadScenario(options.scenario));

  // everything that allocates or creates threads happens here, before the loop starts
  ModalHost host(config);
  auto queues = std::make_unique<LoopQueues>();
  Participant participant(config.node, kIdentityNode);
  NodeIo io(participant, config, *queues);
  const Vec3 p_DC_D(-config.drogue.cg_offset_m, 0.0, 0.0);
  io.PublishModel(host.simulator().description(), p_DC_D);
  // every new linearisation's HoseModel, written by the host's worker before the swap
  host.SetModelPublisher([&io, p_DC_D](const HoseDescriptionData& d) {
    try {
      io.PublishModel(d, p_DC_D);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "aar_node: %s\n", e.what());
    }
  });
  auto loop = std::make_unique<NodeLoop>(config, host, *queues);
  io.Start();

  std::atomic<bool> loop_stop{false};
  host.WatchStop(&loop_stop);  // a lock-step wait for a build ends with the run
  // a jthread: however this function is left, its destructor asks the loop to stop and joins it
  std::jthread loop_thread([&](const std::stop_token& token) {
    const std::stop_callback on_stop(token, [&] { loop_stop.store(true); });
    // the scheduler is raised on this thread only, after every DDS entity exists
    const RealtimeReport rt = ApplyRealtime(config.node.realtime);
    if (!rt.warnings.empty()) std::fprintf(stderr, "aar_node: %s\n", rt.warnings.c_str());
    loop->Run(loop_stop);
  });

  // the demo's host: a player with its own participant, in a thread of this process
  std::unique_ptr<Participant> player_participant;
  std::unique_ptr<ScenarioPlayer> player;
  std::atomic<bool> player_done{false};
  std::jthread player_thread;
  PlayerReport player_report;
  if (options.demo) {
    player_participant = std::make_unique<Participant>(config.node, kIdentityHost);
    PlayerOptions po;
    po.rate_hz = config.node.rate_hz;
    po.lockstep = config.node.timing == TimingMode::kLockstep;
    po.lockstep_pacing = true;  // a demo is watched: in real time in either mode
    if (options.duration_s > 0.0) po.duration_s = options.duration_s;
    player = std::make_unique<ScenarioPlayer>(*player_participant, config, *scenario, po);
    player_thread = std::jthread([&] {
      player_report = player->Run(stop);
      player_done.store(true);
    });
    if (options.status_line) {
      std::fprintf(stderr, "aar_node: demo: %s (%.0f s)\n", scenario->description.c_str(),
                   po.duration_s > 0.0 ? po.duration_s : scenario->duration_s);
    }
  }

  // wait for the end: a signal, the duration, or the demo's last frame
  const auto start = std::chrono::steady_clock::now();
  auto next_status = start;
  while (!stop.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (options.duration_s > 0.0 &&
        now - start >= std::chrono::duration<double>(options.duration_s) && !options.demo) {
      break;
    }
    if (options.demo && player_done.load()) break;
    if (options.status_line && now >= next_status) {
      PrintStatus(io.View(), loop->counters(), false);
      next_status = now + kStatusInterval;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  // shutdown in reverse order
  if (player_thread.joinable()) player_thread.join();
  loop_thread.request_stop();
  loop_thread.join();
  host.StopWorker();
  io.Stop();
  if (options.status_line) {
    const PublishedView v = io.View();
    PrintStatus(v, loop->counters(), true);
    const LoopCounters& c = loop->counters();
    std::fprintf(stderr,
                 "aar_node: %llu frames at %.0f Hz (%s), %llu HoseState written, %llu overruns "
                 "(%llu of the loop's own work), %llu frames blocked, %llu skipped slots, %llu "
                 "simulator faults, %llu samples accepted, "
                 "%llu health reports\n",
                 static_cast<unsigned long long>(c.frames.load()), config.node.rate_hz,
                 config.node.timing == TimingMode::kLockstep ? "lock-step" : "free-running",
                 static_cast<unsigned long long>(v.states_written),
                 static_cast<unsigned long long>(c.overruns.load()),
                 static_cast<unsigned long long>(c.work_overruns.load()),
                 static_cast<unsigned long long>(c.blocked_frames.load()),
                 static_cast<unsigned long long>(c.skipped_slots.load()),
                 static_cast<unsigned long long>(c.faults.load()),
                 static_cast<unsigned long long>(loop->samples_accepted()),
                 static_cast<unsigned long long>(v.health_written));
    std::fprintf(stderr, "aar_node: %llu re-linearisations (%llu refused), HoseModel revision %u\n",
                 static_cast<unsigned long long>(host.relinearisations()),
                 static_cast<unsigned long long>(host.failed_builds()),
                 static_cast<unsigned>(host.simulator().description().revision));
    const DockingCounters& d = v.state.outputs.docking;
    std::fprintf(
        stderr,
        "aar_node: docking: %llu contacts, %llu captures, %llu disconnects, %llu "
        "breakaways, %llu hose whip warnings, %llu missed approaches, %llu "
        "CouplingEvent written, peak coupled root tension %.0f N\n",
        static_cast<unsigned long long>(d.contacts), static_cast<unsigned long long>(d.captures),
        static_cast<unsigned long long>(d.disconnects),
        static_cast<unsigned long long>(d.breakaways),
        static_cast<unsigned long long>(d.whip_warnings),
        static_cast<unsigned long long>(d.missed_approaches),
        static_cast<unsigned long long>(v.events_written), v.state.outputs.coupled_peak_tension_N);
    if (options.demo) {
      std::fprintf(stderr, "aar_node: demo played %llu frames%s\n",
                   static_cast<unsigned long long>(player_report.frames),
                   player_report.matched ? "" : " (the node's reader was not discovered)");
    }
  }
  return kExitOk;
}

}  // namespace aar::node
