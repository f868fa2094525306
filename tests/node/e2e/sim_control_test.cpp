// The operator's commands (aar/SimControl) sent by aar_control to a free-running aar_node while a
// host flies a heaving tanker and a recorder listens, each a separate process on the
// loopback-only profile.

#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"

namespace aar::test::e2e {
namespace {

constexpr double kStopWait_s = 5.0;      // bounds a failing stop only
constexpr double kCommandWait_s = 20.0;  // bounds a failing aar_control only
constexpr double kHostRate_hz = 50.0;
constexpr double kHeave_m = 0.5;      // tanker heave amplitude [m]
constexpr double kHeave_radps = 2.0;  // its angular frequency [rad/s]
constexpr int kStatusRunning = 0;     // ModelStatus of the IDL
constexpr int kStatusFrozen = 2;

// The level tanker of the default configuration heaving by kHeave_m: the hose moves.
node::AircraftSample HeavingTanker(double t, std::uint64_t sequence) {
  node::AircraftSample s = LevelTanker(t, sequence);
  const double w = kHeave_radps;
  s.p_WB.z() += kHeave_m * std::sin(w * t);
  s.v_WB.z() = kHeave_m * w * std::cos(w * t);
  s.a_WB.z() = -kHeave_m * w * w * std::sin(w * t);
  return s;
}

int SendCommand(int domain, const std::vector<std::string>& command,
                const std::filesystem::path& log, int expected = 0) {
  std::vector<std::string> argv = {AAR_CONTROL_EXE, "--config", DefaultConfigPath(), "--set",
                                   "node.domain_id=" + std::to_string(domain)};
  argv.insert(argv.end(), command.begin(), command.end());
  ChildProcess control(argv, log.string());
  const int code = control.Wait(kCommandWait_s);
  if (code != expected) ADD_FAILURE() << control.Log();
  return code;
}

double CoefficientNorm(const Csv& states, std::size_t r) {
  double sum = 0.0;
  for (const char* d : {"tangent", "normal", "binormal"}) {
    for (int k = 0; k < 12; ++k) {
      const double c = states.D(r, "c_" + std::string(d) + std::to_string(k));
      sum += c * c;
    }
  }
  return std::sqrt(sum);
}

TEST(SimControl, FreezeHoldsResetReturnsToSteadyRunResumesTheReelAndParametersReLinearise) {
  const int kDomain = TestDomain(47);
  const auto dir = ScratchDir("control");
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  // re-linearisation on the flight condition is off, so that every new revision comes from a
  // command and can be counted exactly
  // and the node has no bow-wave table, so that a bow-wave switch it is sent is refused by its
  // build (aar_control's own configuration has the table, so it cannot tell beforehand)
  ChildProcess node(
      NodeCommand(kDomain, {"hose.relinearisation.enabled=false", "receiver.flow_table=\"\""}),
      (dir / "node.log").string());
  std::atomic<bool> flying{true};
  std::thread host_thread([&] {
    Host host(kDomain);
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; flying.load(); ++k) {
      const double t = k / kHostRate_hz;
      host.Write(HeavingTanker(t, static_cast<std::uint64_t>(k) + 1));
      std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kHostRate_hz));
    }
  });
  auto pause = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  pause(3.0);  // the hose follows the heave
  EXPECT_EQ(SendCommand(kDomain, {"--freeze"}, dir / "freeze.log"), 0);
  pause(1.0);
  EXPECT_EQ(SendCommand(kDomain, {"--reset"}, dir / "reset.log"), 0);
  pause(1.0);
  EXPECT_EQ(SendCommand(kDomain, {"--run"}, dir / "run.log"), 0);
  pause(1.0);
  // the reel: 0.5 m in steps of node.reel_step_m at node.reel_speed_mps, each a new HoseModel
  EXPECT_EQ(SendCommand(kDomain, {"--hose-length", "29.5"}, dir / "reel.log"), 0);
  pause(2.0);
  EXPECT_EQ(SendCommand(kDomain, {"--parameters", "hose.normal_drag_coefficient=1.1"},
                        dir / "parameters.log"),
            0);
  pause(1.0);
  // refused by the node: aar_control learns it from NodeHealth and fails
  EXPECT_EQ(SendCommand(kDomain, {"--parameters", "flow.receiver_bow_wave.enabled=true"},
                        dir / "refused.log", 1),
            1);
  pause(1.0);
  // a command for another hose is not this node's: neither taken nor refused, and no outcome
  // ever comes for it
  EXPECT_EQ(SendCommand(kDomain, {"--reset", "--set", "node.hose_id=9", "--timeout", "2"},
                        dir / "other.log", 1),
            1);
  pause(1.5);
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  flying.store(false);
  host_thread.join();
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();

  const Csv states = ReadCsv(dir / "hose_state.csv");
  ASSERT_GT(states.rows.size(), 300u) << node.Log() << recorder.Log();
  // the phases in the order the recorder saw them: running, frozen (held, then reset), running
  std::size_t first_frozen = states.rows.size();
  std::size_t last_frozen = 0;
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    if (states.U(r, "status") == kStatusFrozen) {
      first_frozen = std::min(first_frozen, r);
      last_frozen = r;
    }
  }
  ASSERT_LT(first_frozen, states.rows.size()) << "no frozen HoseState";
  ASSERT_GT(first_frozen, 0u);
  ASSERT_LT(last_frozen + 1, states.rows.size()) << "never resumed";
  for (std::size_t r = first_frozen; r <= last_frozen; ++r) {
    ASSERT_EQ(states.U(r, "status"), static_cast<unsigned long long>(kStatusFrozen)) << r;
  }
  for (std::size_t r = last_frozen + 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "status"), static_cast<unsigned long long>(kStatusRunning)) << r;
  }
  // frozen: the coefficients stay exactly as they were, until the reset sets them to the steady
  // state's (all zero) exactly; the heave had moved the hose before
  EXPECT_GT(CoefficientNorm(states, first_frozen), 0.0);
  std::size_t reset_row = first_frozen;
  while (reset_row <= last_frozen && CoefficientNorm(states, reset_row) != 0.0) ++reset_row;
  ASSERT_LE(reset_row, last_frozen) << "the reset did not reach the steady state";
  for (std::size_t r = first_frozen + 1; r < reset_row; ++r) {
    EXPECT_EQ(CoefficientNorm(states, r), CoefficientNorm(states, first_frozen)) << r;
  }
  for (std::size_t r = reset_row; r <= last_frozen; ++r) {
    EXPECT_EQ(CoefficientNorm(states, r), 0.0) << r;
  }
  // running again: the heave moves the hose away from the steady state
  EXPECT_GT(CoefficientNorm(states, states.rows.size() - 1), 0.0);
  // reeled to 29.5 m, one revision per 0.1 m step and one for the parameters
  const std::size_t end = states.rows.size() - 1;
  EXPECT_EQ(states.D(end, "hose_length_m"), 29.5);
  constexpr unsigned long long kRevisions = 1 + 5 + 1;
  EXPECT_EQ(states.U(end, "model_revision"), kRevisions);
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_GE(states.U(r, "model_revision"), states.U(r - 1, "model_revision")) << r;
  }
  // frame numbers go on across freeze and reset
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "frame"), states.U(r - 1, "frame") + 1) << r;
  }
  const Csv health = ReadCsv(dir / "health.csv");
  ASSERT_GT(health.rows.size(), 0u);
  const std::size_t last = health.rows.size() - 1;
  EXPECT_EQ(health.U(last, "commands_accepted"), 5u);
  EXPECT_EQ(health.U(last, "commands_rejected"), 1u);
}

TEST(CommandLines, NonFiniteNumbersAreBadInputBeforeAnyDdsTraffic) {
  // exit 2 at argument parsing: no participant is made, so no domain is needed
  constexpr double kParseWait_s = 10.0;  // bounds a failing program only
  const auto dir = ScratchDir("nonfinite");
  const std::string config = DefaultConfigPath();
  const std::string scenario = std::string(AAR_SOURCE_DIR) + "/config/scenarios/approach.yaml";
  const std::vector<std::vector<std::string>> commands = {
      {AAR_CONTROL_EXE, "--config", config, "--freeze", "--timeout", "nan"},
      {AAR_CONTROL_EXE, "--config", config, "--hose-length", "inf"},
      {AAR_PLAYER_EXE, "--config", config, "--scenario", scenario, "--duration", "nan"},
      {AAR_PLAYER_EXE, "--config", config, "--scenario", scenario, "--rate-hz", "-inf"},
      {AAR_PLAYER_EXE, "--config", config, "--scenario", scenario, "--discovery-timeout", "nan"},
      {AAR_RECORDER_EXE, "--out", dir.string(), "--duration", "nan"},
      {AAR_NODE_EXE, "--config", config, "--duration", "inf"}};
  for (std::size_t i = 0; i < commands.size(); ++i) {
    ChildProcess program(commands[i], (dir / ("run" + std::to_string(i) + ".log")).string());
    EXPECT_EQ(program.Wait(kParseWait_s), 2) << program.Log();
  }
}

}  // namespace
}  // namespace aar::test::e2e
