/// \file
/// aar_player: publishes the aircraft states of a scenario over DDS at a given rate, as a host
/// simulator would (and FrameTick in lock-step). Exit codes: 0 ok (also after SIGINT/SIGTERM),
/// 1 lock-step frames went unanswered, 2 bad input.

#include <cstdio>
#include <string>

#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/scenario.hpp"
#include "node/app/stop_signal.hpp"
#include "node/dds/participant.hpp"
#include "node/player/scenario_player.hpp"

namespace {

int Main(int argc, char** argv) {
  const std::atomic<bool>& stop = aar::node::InstallStopSignals();
  CLI::App app{"aar_player: publishes a scenario's aircraft states over DDS", "aar_player"};
  aar::cli::ConfigOptions config_options;
  aar::cli::AddConfigOptions(app, config_options);
  std::string scenario_path;
  app.add_option("--scenario", scenario_path, "scenario file (config/scenarios/*.yaml)")
      ->required()
      ->type_name("FILE");
  aar::node::PlayerOptions options;
  double rate_hz = 0.0;
  app.add_option("--rate-hz", rate_hz, "frames per second (default: node.rate_hz)")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(1.0, 10000.0))
      ->type_name("HZ");
  app.add_flag("--lockstep", options.lockstep,
               "publish FrameTick after each frame and wait for the node's HoseState");
  app.add_flag("--paced", options.lockstep_pacing,
               "with --lockstep: keep each frame to its slot of wall time, as a real-time host "
               "does (else the next frame follows the node's answer at once)");
  app.add_option("--duration", options.duration_s,
                 "scenario seconds to play (default: the scenario's duration)")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  app.add_option("--start", options.start_s, "scenario time of the first frame")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  app.add_option("--discovery-timeout", options.discovery_timeout_s,
                 "longest wait for the node before the first frame (default 10; longer on a "
                 "secure network, whose handshakes come first)")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::Range(0.0, 3600.0))
      ->type_name("S");
  app.footer("Exit codes: 0 ok, 1 lock-step frames unanswered, 2 bad input.");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;

  return aar::RunGuarded("aar_player", [&] {
    const aar::Config config = aar::cli::Load(config_options);
    const aar::Scenario scenario = aar::LoadScenario(scenario_path);
    options.rate_hz = rate_hz > 0.0 ? rate_hz : config.node.rate_hz;
    aar::node::Participant participant(config.node, aar::node::kIdentityHost);
    aar::node::ScenarioPlayer player(participant, config, scenario, options);
    const aar::node::PlayerReport report = player.Run(stop);
    std::fprintf(stderr, "aar_player: %llu frames of %s%s\n",
                 static_cast<unsigned long long>(report.frames), scenario.source.c_str(),
                 report.matched ? "" : " (no node discovered)");
    if (report.ack_timeouts > 0) {
      std::fprintf(stderr, "aar_player: %llu lock-step frames got no HoseState in time\n",
                   static_cast<unsigned long long>(report.ack_timeouts));
      return static_cast<int>(aar::kExitFailure);
    }
    return static_cast<int>(aar::kExitOk);
  });
}

}  // namespace

int main(int argc, char** argv) { return aar::RunProgramMain("aar_player", Main, argc, argv); }
