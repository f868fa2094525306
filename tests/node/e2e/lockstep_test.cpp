// Lock-step: aar_player publishes the approach scenario frame by frame with FrameTick, aar_node
// steps once per tick, aar_recorder writes the coefficients. The DDS path must change nothing:
// the recorded coefficients equal, bit for bit, those of the same simulator stepped offline
// with the scenario's inputs at the same frame times.

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"

namespace aar::test::e2e {
namespace {

constexpr double kStopWait_s = 5.0;      // only bounds a failing run
constexpr double kPlayerWait_s = 120.0;  // 3 s of scenario in lock-step takes a few seconds
constexpr double kScenarioSeconds = 3.0;

std::string ApproachScenario() {
  return std::string(AAR_SOURCE_DIR) + "/config/scenarios/approach.yaml";
}

TEST(Lockstep, RecordedCoefficientsAreBitIdenticalToTheOfflineSimulator) {
  const int kDomain = TestDomain(46);
  const auto dir = ScratchDir("lockstep");
  const std::string domain = "node.domain_id=" + std::to_string(kDomain);
  ChildProcess recorder(RecorderCommand(kDomain, dir), (dir / "recorder.log").string());
  ChildProcess node(NodeCommand(kDomain, {"node.timing=lockstep"}), (dir / "node.log").string());
  ChildProcess player(
      {AAR_PLAYER_EXE, "--config", DefaultConfigPath(), "--set", domain, "--scenario",
       ApproachScenario(), "--lockstep", "--duration", std::to_string(kScenarioSeconds)},
      (dir / "player.log").string());
  const int player_exit = player.Wait(kPlayerWait_s);
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();
  ASSERT_EQ(player_exit, 0) << player.Log();

  // the offline run: the same simulator, the scenario's inputs at t_k = k dt
  const Config config = LoadConfig(DefaultConfigPath());
  const Scenario scenario = LoadScenario(ApproachScenario());
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const double dt = 1.0 / config.node.rate_hz;
  const auto n_frames = static_cast<std::size_t>(std::floor(kScenarioSeconds / dt + 1e-9)) + 1;
  std::map<unsigned long long, SimOutputs> offline;
  for (std::size_t k = 0; k < n_frames; ++k) {
    ASSERT_EQ(sim.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config),
                                        static_cast<double>(k) * dt)),
              SimStatus::kOk);
    offline[k + 1] = sim.outputs();
  }

  const Csv states = ReadCsv(dir / "hose_state.csv");
  // the player waits for every frame's HoseState; the recorder, discovered independently, may
  // miss the first frames, but from its first one on it sees them all, up to the last
  ASSERT_GT(states.rows.size(), n_frames / 2) << recorder.Log();
  EXPECT_EQ(states.U(states.rows.size() - 1, "frame"), n_frames);
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "frame"), states.U(r - 1, "frame") + 1) << "row " << r;
  }
  const char* directions[3] = {"tangent", "normal", "binormal"};
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    const auto frame = states.U(r, "frame");
    ASSERT_EQ(offline.count(frame), 1u) << frame;
    const SimOutputs& o = offline[frame];
    EXPECT_EQ(states.D(r, "sim_time_s"), o.sim_time_s) << frame;
    for (std::size_t d = 0; d < 3; ++d) {
      for (int k = 0; k < o.coefficients[d].n; ++k) {
        const std::string col = std::string("c_") + directions[d] + std::to_string(k);
        ASSERT_EQ(states.D(r, col), o.coefficients[d].c[static_cast<std::size_t>(k)])
            << col << " frame " << frame;
      }
    }
    EXPECT_EQ(states.D(r, "p_WD_x_m"), o.p_WD.x()) << frame;
    EXPECT_EQ(states.D(r, "p_WD_z_m"), o.p_WD.z()) << frame;
    EXPECT_EQ(states.D(r, "tension_root_N"), o.tension_root_N) << frame;
  }
  // end-to-end latency of the lock-step path (reported, not asserted)
  std::vector<double> latency_us;
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    latency_us.push_back(1e-3 *
                         (states.D(r, "receive_time_ns") - states.D(r, "tanker_source_time_ns")));
  }
  std::sort(latency_us.begin(), latency_us.end());
  RecordProperty("e2e_latency_p50_us", std::to_string(latency_us[latency_us.size() / 2]));
  RecordProperty("e2e_latency_max_us", std::to_string(latency_us.back()));
}

}  // namespace
}  // namespace aar::test::e2e
