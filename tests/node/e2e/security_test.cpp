// DDS-Security on the simulator network: aar_node, its host, the image generator and the
// operator station each with its own identity from tools/make_security.sh. A participant without
// a valid identity (plain DDS, or a certificate of another CA) is not heard by the node; an image
// generator's identity cannot command it; with the right identities the lock-step runs.

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/test_security.hpp"

namespace aar::test::e2e {
namespace {
namespace fdds = eprosima::fastdds::dds;

constexpr double kStopWait_s = 5.0;     // only bounds a failing run
constexpr double kHostRate_hz = 50.0;   // the hosts' rate of AircraftState
constexpr double kFly_s = 2.0;          // each host flies this long [s]
constexpr double kHealthWait_s = 10.0;  // a NodeHealth report (1 Hz) within this, or a failure
constexpr double kMatchWait_s = 30.0;   // a secure host's writer matched within this (bounds only)
constexpr int kCommandWait_s = 20;      // aar_control's run, its 5 s timeout included
constexpr int kStatusWaiting = 4;       // ModelStatus MODEL_WAITING of the IDL

// The security of `dir` for `identity`.
node::SecurityFiles Files(const std::filesystem::path& dir, const char* identity) {
  return node::SecurityFilesFor(SecurityConfig{true, dir.string(), ""}, identity);
}

// Straight and level tanker states at kHostRate_hz for kFly_s of wall time, from sequence `seq`,
// once the node's reader has matched the host's writer (its handshakes done; bounded)
void Fly(Host& host, std::uint64_t& seq) {
  EXPECT_TRUE(host.WaitForReader(kMatchWait_s)) << "the node's reader never matched the host";
  const auto start = std::chrono::steady_clock::now();
  const auto n = static_cast<int>(kFly_s * kHostRate_hz);
  for (int k = 0; k < n; ++k) {
    ++seq;
    host.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
    std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kHostRate_hz));
  }
}

// The node's NodeHealth as an image generator (read only) sees it, in this process.
class HealthWatch {
 public:
  HealthWatch(int domain, const node::SecurityFiles& security)
      : participant_(node::DefaultQosProfileFile(), domain, security),
        reader_(participant_.CreateReader(
            participant_.GetTopic(node::kTopicNodeHealth,
                                  fdds::TypeSupport(new ::aar::NodeHealthPubSubType)),
            "node_health_reader")) {}

  // The first report written after this call (false when none came within kHealthWait_s).
  bool Next(::aar::NodeHealth& health) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kHealthWait_s);
    while (reader_->take_next_sample(&health, &info_) == ReturnCode_t::RETCODE_OK) {
    }  // older reports
    while (std::chrono::steady_clock::now() < deadline) {
      if (reader_->take_next_sample(&health, &info_) == ReturnCode_t::RETCODE_OK &&
          info_.valid_data) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

 private:
  node::Participant participant_;
  fdds::DataReader* reader_;
  fdds::SampleInfo info_;
};

// A scratch folder with the network's security files in net/ and those of another CA in rogue/.
struct Network {
  std::filesystem::path dir, net, rogue;
};

Network MakeNetwork(const std::string& name) {
  Network n;
  n.dir = ScratchDir(name);
  n.net = n.dir / "net";
  n.rogue = n.dir / "rogue";
  std::string error;
  if (!MakeSecurityFiles(n.net, error) || !MakeSecurityFiles(n.rogue, error)) {
    ADD_FAILURE() << "tools/make_security.sh: " << error;
  }
  return n;
}

std::vector<std::string> Plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The network's governance with write access control off on every topic.
std::string LaxGovernance() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>false</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

TEST(Security, AParticipantWithoutAValidIdentityIsNotHeardByTheNode) {
  const int kDomain = TestDomain(60);
  const Network n = MakeNetwork("security_identity");
  ASSERT_FALSE(HasFailure());
  ChildProcess node(NodeCommand(kDomain, SecuritySettings(n.net)), (n.dir / "node.log").string());
  HealthWatch watch(kDomain, Files(n.net, node::kIdentityIg));
  std::uint64_t seq = 0;
  {
    // a host without security, and one whose certificate another CA signed, fly together
    Host plain(kDomain);
    Host rogue(kDomain, Files(n.rogue, node::kIdentityHost));
    const auto start = std::chrono::steady_clock::now();
    const auto frames = static_cast<int>(kFly_s * kHostRate_hz);
    for (int k = 0; k < frames; ++k) {
      ++seq;
      plain.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
      rogue.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
      std::this_thread::sleep_until(start + std::chrono::duration<double>((k + 1) / kHostRate_hz));
    }
  }
  ::aar::NodeHealth health;
  ASSERT_TRUE(watch.Next(health)) << "no NodeHealth reached the image generator: " << node.Log();
  EXPECT_EQ(health.samples_accepted(), 0u) << "the node took a sample of an unauthenticated host";
  for (std::size_t reason = 0; reason < 8; ++reason) {
    EXPECT_EQ(health.rejected_by_reason()[reason], 0u) << "not even seen: reason " << reason;
  }
  EXPECT_EQ(static_cast<int>(health.status()), kStatusWaiting);
  EXPECT_EQ(health.frames(), 0u);
  {
    // the network's host: heard, and the node runs
    Host host(kDomain, Files(n.net, node::kIdentityHost));
    Fly(host, seq);
    ASSERT_TRUE(watch.Next(health));
  }
  EXPECT_GT(health.samples_accepted(), 0u) << node.Log();
  EXPECT_GT(health.frames(), 0u);
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  RecordProperty("samples_accepted_from_the_network_host",
                 std::to_string(health.samples_accepted()));
}

TEST(Security, AnImageGeneratorCannotCommandTheNodeAndTheOperatorCan) {
  const int kDomain = TestDomain(61);
  const Network n = MakeNetwork("security_command");
  ASSERT_FALSE(HasFailure());
  ChildProcess node(NodeCommand(kDomain, SecuritySettings(n.net)), (n.dir / "node.log").string());
  HealthWatch watch(kDomain, Files(n.net, node::kIdentityIg));
  Host host(kDomain, Files(n.net, node::kIdentityHost));
  std::uint64_t seq = 0;
  Fly(host, seq);
  auto control = [&](const std::string& identity) {
    std::vector<std::string> argv = {AAR_CONTROL_EXE,
                                     "--config",
                                     DefaultConfigPath(),
                                     "--set",
                                     "node.domain_id=" + std::to_string(kDomain),
                                     "--freeze",
                                     "--timeout",
                                     "5"};
    for (const std::string& s : SecuritySettings(n.net, identity)) argv = Plus(argv, {"--set", s});
    return RunArgv(argv, kCommandWait_s);
  };
  // aar_control with the image generator's identity: its permissions allow no SimControl
  // writer, so the command is refused before anything is sent (bad input, the topic named)
  const CommandResult as_ig = control(node::kIdentityIg);
  EXPECT_EQ(as_ig.exit_code, 2) << as_ig.err;
  EXPECT_NE(as_ig.err.find("node.security"), std::string::npos) << as_ig.err;
  EXPECT_NE(as_ig.err.find(node::kTopicSimControl), std::string::npos) << as_ig.err;
  {
    // a participant without security writes CMD_FREEZE: the node never matches it
    Host plain(kDomain);
    auto* writer = plain.participant().CreateWriter(
        plain.participant().GetTopic(node::kTopicSimControl,
                                     fdds::TypeSupport(new ::aar::SimControlPubSubType)),
        "sim_control_writer");
    ::aar::SimControl freeze;
    freeze.hose_id(static_cast<std::uint32_t>(LoadConfig(DefaultConfigPath()).node.hose_id));
    freeze.command(::aar::CMD_FREEZE);
    for (std::uint64_t k = 1; k <= 20; ++k) {
      freeze.sequence_number(k);
      writer->write(&freeze);
      ++seq;
      host.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kHostRate_hz));
    }
    // the image generator's identity on a library whose own checks are bypassed: a governance
    // without write access control, signed here with the CA's key, lets it create a SimControl
    // writer; the node checks the remote writer against the IG's permissions and never matches
    const std::filesystem::path lax = n.dir / "lax";
    std::filesystem::copy(n.net, lax);
    std::ofstream(n.dir / "lax_governance.xml") << LaxGovernance();
    const CommandResult sign =
        RunArgv({"openssl", "smime", "-sign", "-in", (n.dir / "lax_governance.xml").string(),
                 "-text", "-out", (lax / "governance.p7s").string(), "-signer",
                 (lax / "permissions_ca.pem").string(), "-inkey", (lax / "ca_key.pem").string()});
    ASSERT_EQ(sign.exit_code, 0) << sign.err;
    node::Participant rogue_ig(node::DefaultQosProfileFile(), kDomain,
                               Files(lax, node::kIdentityIg));
    auto* forged =
        rogue_ig.CreateWriter(rogue_ig.GetTopic(node::kTopicSimControl,
                                                fdds::TypeSupport(new ::aar::SimControlPubSubType)),
                              "sim_control_writer");
    for (std::uint64_t k = 21; k <= 40; ++k) {
      freeze.sequence_number(k);
      forged->write(&freeze);
      ++seq;
      host.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kHostRate_hz));
    }
    Fly(host, seq);
  }
  // the host keeps flying while the reports are read: one written after it stopped would show
  // HOLD or RUNNING by the phase of the node's 1 Hz report alone
  std::atomic<bool> flying{true};
  std::thread keep_flying([&] {
    while (flying.load()) Fly(host, seq);
  });
  const auto land = [&] {
    flying.store(false);
    keep_flying.join();
  };
  ::aar::NodeHealth health;
  if (!watch.Next(health)) {
    land();
    FAIL() << "no NodeHealth reached the image generator: " << node.Log();
  }
  // no command was carried out or reached the loop; a SimControl sample the node's reader could
  // not decode would be counted with the rejected ones (seen once in five runs), so that count
  // is reported, not asserted
  EXPECT_EQ(health.commands_accepted(), 0u);
  EXPECT_EQ(health.last_command_sequence(), 0u) << "a command reached the node";
  RecordProperty("commands_rejected_by_the_secure_node",
                 std::to_string(health.commands_rejected()));
  EXPECT_EQ(static_cast<int>(health.status()), 0) << "MODEL_RUNNING: not frozen";
  // the operator's identity: carried out
  const CommandResult as_operator = control(node::kIdentityOperator);
  EXPECT_EQ(as_operator.exit_code, 0) << as_operator.err;
  const bool reported = watch.Next(health);
  land();
  ASSERT_TRUE(reported);
  EXPECT_EQ(health.commands_accepted(), 1u);
  EXPECT_EQ(static_cast<int>(health.status()), 2) << "MODEL_FROZEN by the operator's command";
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
}

TEST(Security, AnImpostorsHoseStateReachesNoImageGeneratorOfTheNetwork) {
  const int kDomain = TestDomain(69);
  const Network n = MakeNetwork("security_impostor");
  ASSERT_FALSE(HasFailure());
  constexpr std::uint64_t kImpostorFrame = 1'000'000'000;  // far from any real frame
  ChildProcess node(NodeCommand(kDomain, SecuritySettings(n.net)), (n.dir / "node.log").string());
  Host host(kDomain, Files(n.net, node::kIdentityHost));
  // the image generator of the network: HoseModel and HoseState, with each sample's writer
  node::Participant ig(node::DefaultQosProfileFile(), kDomain, Files(n.net, node::kIdentityIg));
  auto* models = ig.CreateReader(
      ig.GetTopic(node::kTopicHoseModel, fdds::TypeSupport(new ::aar::HoseModelPubSubType)),
      "hose_model_reader");
  auto* states = ig.CreateReader(
      ig.GetTopic(node::kTopicHoseState, fdds::TypeSupport(new ::aar::HoseStatePubSubType)),
      "hose_state_reader");
  // impostors on the node's topic: plain DDS, and a "node" identity of another CA
  node::Participant plain(node::DefaultQosProfileFile(), kDomain);
  node::Participant rogue(node::DefaultQosProfileFile(), kDomain,
                          Files(n.rogue, node::kIdentityNode));
  std::vector<fdds::DataWriter*> impostors;
  for (node::Participant* p : {&plain, &rogue}) {
    impostors.push_back(p->CreateWriter(
        p->GetTopic(node::kTopicHoseState, fdds::TypeSupport(new ::aar::HoseStatePubSubType)),
        "hose_state_writer"));
  }
  auto fake = std::make_unique<::aar::HoseState>();
  fake->hose_id(static_cast<std::uint32_t>(LoadConfig(DefaultConfigPath()).node.hose_id));
  fake->tension_root_N(1e9);
  auto sample = std::make_unique<::aar::HoseState>();
  auto model = std::make_unique<::aar::HoseModel>();
  fdds::SampleInfo info;
  std::set<std::string> state_writers;
  std::string model_participant;
  std::size_t received = 0;
  std::size_t faked = 0;
  auto prefix = [](const fdds::SampleInfo& i) {
    std::ostringstream text;
    text << i.sample_identity.writer_guid().guidPrefix;
    return text.str();
  };
  // the network's host heard by the node and the node's HoseState by the image generator, their
  // handshakes done (the impostors' writers never match a reader of the network)
  ASSERT_TRUE(host.WaitForReader(kMatchWait_s)) << node.Log();
  ASSERT_TRUE(WaitForWriter(states, kMatchWait_s)) << node.Log();
  std::uint64_t seq = 0;
  const auto frames = static_cast<int>(2.0 * kFly_s * kHostRate_hz);
  for (int k = 0; k < frames; ++k) {
    ++seq;
    host.Write(LevelTanker(static_cast<double>(seq) / kHostRate_hz, seq));
    fake->frame(kImpostorFrame + static_cast<std::uint64_t>(k));
    for (fdds::DataWriter* w : impostors) w->write(fake.get());
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kHostRate_hz));
    while (models->take_next_sample(model.get(), &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) model_participant = prefix(info);
    }
    while (states->take_next_sample(sample.get(), &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received;
      faked += sample->frame() >= kImpostorFrame;
      state_writers.insert(prefix(info));
    }
  }
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  ASSERT_GT(received, 0u) << "no HoseState of the node reached the image generator";
  EXPECT_EQ(faked, 0u) << "an impostor's HoseState reached the image generator";
  ASSERT_FALSE(model_participant.empty()) << "no HoseModel";
  // every HoseState came from the participant that published the HoseModel: the node
  EXPECT_EQ(state_writers, (std::set<std::string>{model_participant}));
  RecordProperty("hose_states_received", std::to_string(received));
}

TEST(Security, TheLockStepRunsWithTheNetworksIdentities) {
  const int kDomain = TestDomain(62);
  const Network n = MakeNetwork("security_lockstep");
  ASSERT_FALSE(HasFailure());
  constexpr double kScenarioSeconds = 2.0;
  constexpr double kPlayerWait_s = 90.0;  // bounds a failing run only
  // the player's wait for the node's readers: the handshakes of three endpoints have taken more
  // than the default 10 s on a loaded machine (a frame then went unanswered); bounds only
  constexpr double kDiscovery_s = 45.0;
  const std::vector<std::string> secure = SecuritySettings(n.net);
  ChildProcess node(NodeCommand(kDomain, Plus({"node.timing=lockstep"}, secure)),
                    (n.dir / "node.log").string());
  std::vector<std::string> recorder_argv = RecorderCommand(kDomain, n.dir / "rec");
  recorder_argv = Plus(recorder_argv, {"--config", DefaultConfigPath()});
  for (const std::string& s : secure) recorder_argv = Plus(recorder_argv, {"--set", s});
  ChildProcess recorder(recorder_argv, (n.dir / "recorder.log").string());
  // the recorder's handshakes with the node (authentication, then the crypto tokens of each
  // endpoint) before the run, which takes only two seconds: the node reports NodeHealth at 1 Hz
  // while it waits, and the recorder writes each report through to health.csv at once
  const auto handshaken = [&] {
    std::ifstream health(n.dir / "rec" / "health.csv");
    std::string line;
    int lines = 0;
    while (std::getline(health, line)) ++lines;
    return lines >= 2;  // the header and a report
  };
  ASSERT_TRUE(WaitUntil(kMatchWait_s, handshaken))
      << "no NodeHealth reached the recorder: " << recorder.Log();
  // the other endpoints' crypto tokens follow within a few heartbeats
  constexpr double kEndpointsSettle_s = 1.0;
  std::this_thread::sleep_for(std::chrono::duration<double>(kEndpointsSettle_s));
  std::vector<std::string> player_argv = {
      AAR_PLAYER_EXE,
      "--config",
      DefaultConfigPath(),
      "--set",
      "node.domain_id=" + std::to_string(kDomain),
      "--scenario",
      std::string(AAR_SOURCE_DIR) + "/config/scenarios/straight.yaml",
      "--lockstep",
      "--duration",
      std::to_string(kScenarioSeconds),
      "--discovery-timeout",
      std::to_string(kDiscovery_s)};
  for (const std::string& s : secure) player_argv = Plus(player_argv, {"--set", s});
  ChildProcess player(player_argv, (n.dir / "player.log").string());
  const int player_exit = player.Wait(kPlayerWait_s);
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();
  // exit 0: every lock-step frame got its HoseState back in time
  ASSERT_EQ(player_exit, 0) << player.Log();
  const Config config = LoadConfig(DefaultConfigPath());
  const auto n_frames =
      static_cast<unsigned long long>(std::llround(kScenarioSeconds * config.node.rate_hz)) + 1;
  const Csv states = ReadCsv(n.dir / "rec" / "hose_state.csv");
  // the recorder (an image generator's identity) may miss the first frames, none after
  ASSERT_GT(states.rows.size(), n_frames / 2) << recorder.Log();
  EXPECT_EQ(states.U(states.rows.size() - 1, "frame"), n_frames);
  for (std::size_t r = 1; r < states.rows.size(); ++r) {
    ASSERT_EQ(states.U(r, "frame"), states.U(r - 1, "frame") + 1) << "row " << r;
  }
}

}  // namespace
}  // namespace aar::test::e2e
