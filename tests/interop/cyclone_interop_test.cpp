// Interoperability with a second DDS vendor: Eclipse Cyclone DDS 0.10 peers, built from
// idl/aar.idl by Cyclone's own idlc and linked against nothing of aar's DDS side, talk to a real
// aar_node (Fast DDS 2.9) over the loopback profiles (config/dds/aar_loopback.xml for Fast DDS,
// config/dds/cyclone_loopback.xml for Cyclone: 127.0.0.1 only, no multicast).

#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/modal_simulator.hpp"
#include "tests/interop/cyclone_peer.hpp"
#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/test_domain.hpp"

namespace aar::test::interop {
namespace {

constexpr double kStopWait_s = 5.0;   // only bounds a failing run
constexpr double kPeerWait_s = 60.0;  // a peer ends by itself well within this
constexpr double kAlpha_rad = 0.05;   // the host's angle of attack [rad]

std::string Source(const std::string& relative) {
  return std::string(AAR_SOURCE_DIR) + "/" + relative;
}

nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

TEST(CycloneInterop, ALateCycloneImageGeneratorRebuildsTheHoseOfTheNodeExactly) {
  const int domain = TestDomain(49);
  const auto dir = e2e::ScratchDir("interop_ig");
  const std::string on_domain = "node.domain_id=" + std::to_string(domain);
  constexpr int kPoints = 33;
  // the recorder (Fast DDS, the same header) is the node's own reconstruction; turbulence moves
  // the hose so that every coefficient changes from frame to frame
  ChildProcess recorder(e2e::RecorderCommand(domain, dir / "recorder", kPoints),
                        (dir / "recorder.log").string());
  ChildProcess node(e2e::NodeCommand(domain, {"flow.turbulence.enabled=true"}),
                    (dir / "node.log").string());
  ChildProcess player(
      {AAR_PLAYER_EXE, "--config", Source("config/c130_gripen.yaml"), "--set", on_domain,
       "--scenario", Source("config/scenarios/straight.yaml"), "--duration", "9"},
      (dir / "player.log").string());
  // the image generator joins while the node runs: the HoseModel reaches it by transient local
  constexpr auto kJoinAfter = std::chrono::seconds(3);
  std::this_thread::sleep_for(kJoinAfter);
  ChildProcess ig({CYCLONE_IG_PEER_EXE, "--config", Source("config/dds/cyclone_loopback.xml"),
                   "--out", (dir / "ig").string(), "--domain", std::to_string(domain), "--points",
                   std::to_string(kPoints), "--duration", "4"},
                  (dir / "ig.log").string());
  EXPECT_EQ(ig.Wait(kPeerWait_s), 0) << ig.Log();
  EXPECT_EQ(player.Wait(kPeerWait_s), 0) << player.Log();
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();

  // late join: the model within 0.5 s of the reader's match (the writer's heartbeat period in
  // config/dds/aar_loopback.xml is 0.1 s; Fast DDS's default of 3 s would miss it)
  const nlohmann::json summary = ReadJson(dir / "ig" / "summary.json");
  ASSERT_TRUE(summary.contains("model_ns")) << ig.Log();
  constexpr double kLateJoinBound_s = 0.5;
  const double join_s =
      1e-9 * (summary["model_ns"].get<double>() - summary["matched_ns"].get<double>());
  EXPECT_GE(summary["matched_ns"].get<double>(), 0.0);
  EXPECT_LT(join_s, kLateJoinBound_s);
  RecordProperty("hose_model_after_match_s", std::to_string(join_s));

  // the same frames rebuilt on both sides agree to 1e-9 m (the values cross the wire
  // bit-identically and both sides run the same header on them, so the difference is 0)
  constexpr double kSameHose_m = 1e-9;
  const e2e::Csv ours = e2e::ReadCsv(dir / "recorder" / "hose_points.csv");
  const e2e::Csv theirs = e2e::ReadCsv(dir / "ig" / "hose_points.csv");
  std::map<std::pair<unsigned long long, unsigned long long>, std::size_t> index;
  for (std::size_t r = 0; r < ours.rows.size(); ++r) {
    index[{ours.U(r, "frame"), ours.U(r, "index")}] = r;
  }
  std::size_t compared = 0;
  double worst = 0.0;
  for (std::size_t r = 0; r < theirs.rows.size(); ++r) {
    const auto it = index.find({theirs.U(r, "frame"), theirs.U(r, "index")});
    if (it == index.end()) continue;
    for (const char* axis : {"x_m", "y_m", "z_m"}) {
      worst = std::max(worst, std::abs(theirs.D(r, axis) - ours.D(it->second, axis)));
    }
    ++compared;
  }
  // 4 s of a 100 Hz node is 400 hoses; half of them rules out a run that barely overlapped
  constexpr std::size_t kMinHoses = 200;
  EXPECT_GE(compared, kMinHoses * kPoints) << ig.Log() << recorder.Log();
  EXPECT_LE(worst, kSameHose_m);
  RecordProperty("hoses_compared", std::to_string(compared / kPoints));
  RecordProperty("largest_difference_m", std::to_string(worst));
}

TEST(CycloneInterop, ACycloneHostDrivesTheNodeInLockstepAndGetsTheOfflineResultBitForBit) {
  const int domain = TestDomain(50);
  const auto dir = e2e::ScratchDir("interop_host");
  const Config config = LoadConfig(Source("config/c130_gripen.yaml"));
  constexpr int kFrames = 200;
  ChildProcess node(e2e::NodeCommand(domain, {"node.timing=lockstep"}),
                    (dir / "node.log").string());
  char number[64];
  auto text = [&](double v) {
    std::snprintf(number, sizeof number, "%.17g", v);
    return std::string(number);
  };
  ChildProcess host(
      {CYCLONE_HOST_PEER_EXE, "--config", Source("config/dds/cyclone_loopback.xml"), "--out",
       (dir / "host").string(), "--domain", std::to_string(domain), "--frames",
       std::to_string(kFrames), "--rate", text(config.node.rate_hz), "--tas",
       text(config.flight.true_airspeed_mps), "--altitude", text(config.flight.altitude_m),
       "--alpha", text(kAlpha_rad), "--tanker-id", std::to_string(config.node.tanker_id)},
      (dir / "host.log").string());
  EXPECT_EQ(host.Wait(kPeerWait_s), 0) << host.Log() << node.Log();
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();

  const nlohmann::json s = ReadJson(dir / "host" / "summary.json");
  ASSERT_TRUE(s.contains("health_after")) << host.Log();
  // before its first sample the node waits (MODEL_WAITING), stepping nothing
  EXPECT_EQ(s["health_before"]["status"].get<int>(), static_cast<int>(aar_MODEL_WAITING));
  EXPECT_EQ(s["health_before"]["frames"].get<int>(), 0);
  EXPECT_EQ(s["health_before"]["samples_accepted"].get<int>(), 0);
  // every tick answered, every HoseState RUNNING, every sample accepted
  EXPECT_EQ(s["answered"].get<int>(), kFrames);
  EXPECT_EQ(s["running"].get<int>(), s["states"].get<int>());
  EXPECT_TRUE(s["health_after"]["found"].get<bool>());
  EXPECT_EQ(s["health_after"]["status"].get<int>(), static_cast<int>(aar_MODEL_RUNNING));
  EXPECT_EQ(s["health_after"]["samples_accepted"].get<int>(), kFrames);
  EXPECT_EQ(s["health_after"]["rejected"].get<int>(), 0);
  EXPECT_EQ(s["last_frame"].get<int>(), kFrames);

  // the same simulator stepped offline with the same states: equal bit for bit
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const double dt = 1.0 / config.node.rate_hz;
  for (int k = 0; k < kFrames; ++k) {
    const aar_AircraftState a = aar::interop::LevelTanker(
        static_cast<std::uint32_t>(config.node.tanker_id), k * dt,
        static_cast<std::uint64_t>(k) + 1, config.flight.true_airspeed_mps,
        config.flight.altitude_m, kAlpha_rad);
    SimInputs in;
    in.tanker.p_WB = Vec3(a.p_WB_m.x, a.p_WB_m.y, a.p_WB_m.z);
    in.tanker.v_WB = Vec3(a.v_WB_mps.x, a.v_WB_mps.y, a.v_WB_mps.z);
    in.tanker.a_WB = Vec3(a.a_WB_mps2.x, a.a_WB_mps2.y, a.a_WB_mps2.z);
    in.tanker.q_WB = QuatFromWxyz(a.q_WB.w, a.q_WB.x, a.q_WB.y, a.q_WB.z);
    in.tanker.w_WB_B = Vec3(a.w_WB_B_radps.x, a.w_WB_B_radps.y, a.w_WB_B_radps.z);
    in.tanker.true_airspeed_mps = a.true_airspeed_mps;
    in.tanker.alpha_rad = a.alpha_rad;
    in.tanker.beta_rad = a.beta_rad;
    in.tanker.pressure_altitude_m = a.pressure_altitude_m;
    ASSERT_EQ(sim.Step(in), SimStatus::kOk) << k;
  }
  const SimOutputs& o = sim.outputs();
  std::ifstream last(dir / "host" / "last_state.txt");
  std::string key;
  int compared = 0;
  while (last >> key) {
    if (key == "c") {
      std::size_t d = 0;
      std::size_t k = 0;
      double value = 0.0;
      last >> d >> k >> value;
      ASSERT_LT(d, 3u);
      EXPECT_EQ(value, o.coefficients[d].c[k]) << "direction " << d << " k " << k;
      ++compared;
    } else if (key == "p_WD_m") {
      double x = 0.0;
      double y = 0.0;
      double z = 0.0;
      last >> x >> y >> z;
      EXPECT_EQ(Vec3(x, y, z), o.p_WD);
    } else if (key == "tension_root_N") {
      double t = 0.0;
      last >> t;
      EXPECT_EQ(t, o.tension_root_N);
    } else {
      std::string rest;
      std::getline(last, rest);
    }
  }
  EXPECT_EQ(compared, o.coefficients[0].n + o.coefficients[1].n + o.coefficients[2].n);
}

}  // namespace
}  // namespace aar::test::interop
