#include "node/dds/participant.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/program.hpp"
#include "tests/support/test_domain.hpp"
#include "tests/support/test_security.hpp"

namespace aar::node {
namespace {
namespace dds = eprosima::fastdds::dds;
using aar::test::TestDomain;

// Discovery over loopback with 100 ms initial announcements takes well under a second; the
// bound is generous for a loaded 2-core CI machine and only limits a failing run.
constexpr auto kDiscoveryTimeout = std::chrono::seconds(10);

template <class Pred>
bool WaitFor(Pred pred, std::chrono::steady_clock::duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

TEST(Participant, PublishesAndTakesAHoseStateOverTheLoopbackProfile) {
  // two participants in one process, so that discovery and a transport are really used
  Participant pub(DefaultQosProfileFile(), TestDomain(40));
  Participant sub(DefaultQosProfileFile(), TestDomain(40));
  dds::Topic* pub_topic = pub.GetTopic(kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType));
  dds::Topic* sub_topic = sub.GetTopic(kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType));
  dds::DataWriter* writer = pub.CreateWriter(pub_topic, "hose_state_writer");
  dds::DataReader* reader = sub.CreateReader(sub_topic, "hose_state_reader");

  ASSERT_TRUE(WaitFor(
      [&] {
        dds::SubscriptionMatchedStatus st;
        reader->get_subscription_matched_status(st);
        return st.current_count > 0;
      },
      kDiscoveryTimeout));

  HoseState sent;
  sent.hose_id(1);
  sent.frame(42);
  sent.n_normal(12);
  sent.c_normal_m()[3] = 0.125;
  sent.tension_root_N(2345.5);

  HoseState received;
  dds::SampleInfo info;
  // best effort: a sample written before the reader's side has matched may be lost; rewrite
  ASSERT_TRUE(WaitFor(
      [&] {
        writer->write(&sent);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return reader->take_next_sample(&received, &info) == ReturnCode_t::RETCODE_OK &&
               info.valid_data;
      },
      kDiscoveryTimeout));
  EXPECT_TRUE(received == sent);
}

TEST(Participant, WriterAndReaderQosComeFromTheProfile) {
  Participant p(DefaultQosProfileFile(), TestDomain(40));
  dds::Topic* topic = p.GetTopic(kTopicHoseModel, dds::TypeSupport(new HoseModelPubSubType));
  dds::DataWriter* writer = p.CreateWriter(topic, "hose_model_writer");
  EXPECT_EQ(writer->get_qos().reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer->get_qos().durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  dds::Topic* state = p.GetTopic(kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType));
  dds::DataWriter* state_writer = p.CreateWriter(state, "hose_state_writer");
  EXPECT_EQ(state_writer->get_qos().reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(state_writer->get_qos().history().depth, 1);
}

TEST(Participant, EveryTopicHasAUsableWriterAndReaderProfile) {
  // Fast DDS checks resource limits only when an entity is created: create every one
  {
    Participant p(DefaultQosProfileFile(), TestDomain(40));
    struct Entry {
      const char* topic;
      dds::TypeSupport type;
      const char* profile;
    };
    const Entry entries[] = {
        {kTopicAircraftState, dds::TypeSupport(new AircraftStatePubSubType), "aircraft_state"},
        {kTopicFrameTick, dds::TypeSupport(new FrameTickPubSubType), "frame_tick"},
        {kTopicSimControl, dds::TypeSupport(new SimControlPubSubType), "sim_control"},
        {kTopicHoseModel, dds::TypeSupport(new HoseModelPubSubType), "hose_model"},
        {kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType), "hose_state"},
        {kTopicCouplingEvent, dds::TypeSupport(new CouplingEventPubSubType), "coupling_event"},
        {kTopicNodeHealth, dds::TypeSupport(new NodeHealthPubSubType), "node_health"},
        {kTopicNodeHealth2, dds::TypeSupport(new NodeHealth2PubSubType), "node_health"},
    };
    for (const Entry& e : entries) {
      dds::Topic* topic = p.GetTopic(e.topic, e.type);
      EXPECT_NO_THROW(p.CreateWriter(topic, std::string(e.profile) + "_writer")) << e.profile;
      EXPECT_NO_THROW(p.CreateReader(topic, std::string(e.profile) + "_reader")) << e.profile;
    }
  }
}

TEST(Participant, AnUnknownWriterProfileIsAClearError) {
  Participant p(DefaultQosProfileFile(), TestDomain(40));
  dds::Topic* topic = p.GetTopic(kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType));
  EXPECT_THROW(p.CreateWriter(topic, "no_such_profile"), std::runtime_error);
}

TEST(Participant, AMissingProfileFileIsAClearError) {
  EXPECT_THROW(Participant("/nonexistent/profile.xml", 0), std::runtime_error);
}

TEST(Participant, ABadProfileFileIsBadInputNamingTheKeyAndTheFile) {
  const std::string bad = std::string(AAR_BINARY_DIR) + "/participant_test_bad_qos.xml";
  std::ofstream(bad) << "<dds><profiles><participant profile_name=\"x\"><rtps>\n";
  const std::string folder = std::string(AAR_BINARY_DIR);
  for (const std::string& file : {bad, folder, std::string("/nonexistent/profile.xml")}) {
    try {
      Participant p(file, TestDomain(40));
      ADD_FAILURE() << "accepted " << file;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("node.qos_profile"), std::string::npos) << what;
      EXPECT_NE(what.find(file), std::string::npos) << what;
    }
  }
}

TEST(ParticipantSecurity, OffUnlessEnabled) {
  SecurityConfig security;
  security.directory = "/nonexistent";
  EXPECT_FALSE(SecurityFilesFor(security, kIdentityNode).enabled());
}

TEST(ParticipantSecurity, EachIdentityTakesItsOwnFilesOrTheConfiguredOne) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aar_participant_security_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name :
       {"identity_ca.pem", "permissions_ca.pem", "governance.p7s", "node_cert.pem", "node_key.pem",
        "node_permissions.p7s", "ig_cert.pem", "ig_key.pem", "ig_permissions.p7s"}) {
    std::ofstream(dir / name) << "x";
  }
  SecurityConfig security{true, dir.string(), ""};
  const SecurityFiles own = SecurityFilesFor(security, kIdentityNode);
  EXPECT_TRUE(own.enabled());
  EXPECT_EQ(own.certificate, (dir / "node_cert.pem").string());
  EXPECT_EQ(own.private_key, (dir / "node_key.pem").string());
  EXPECT_EQ(own.permissions, (dir / "node_permissions.p7s").string());
  EXPECT_EQ(own.governance, (dir / "governance.p7s").string());
  security.identity = kIdentityIg;
  EXPECT_EQ(SecurityFilesFor(security, kIdentityNode).certificate, (dir / "ig_cert.pem").string());
  // an identity whose files are not there: bad input naming the key, the folder and the file
  security.identity = kIdentityOperator;
  try {
    (void)SecurityFilesFor(security, kIdentityNode);
    ADD_FAILURE() << "accepted an identity without files";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("node.security.directory = " + dir.string()), std::string::npos) << what;
    EXPECT_NE(what.find("operator_cert.pem"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(ParticipantSecurity, PermissionsDecideWhichTopicsAnIdentityMayPublish) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aar_participant_secure_" + std::to_string(::getpid()));
  std::string error;
  ASSERT_TRUE(aar::test::MakeSecurityFiles(dir, error)) << error;
  SecurityConfig security{true, dir.string(), ""};
  {
    // the image generator reads everything and may write nothing
    Participant ig(DefaultQosProfileFile(), TestDomain(40),
                   SecurityFilesFor(security, kIdentityIg));
    dds::Topic* control = ig.GetTopic(kTopicSimControl, dds::TypeSupport(new SimControlPubSubType));
    try {
      ig.CreateWriter(control, "sim_control_writer");
      ADD_FAILURE() << "an image generator may publish SimControl";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("node.security"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(kTopicSimControl), std::string::npos) << e.what();
    }
    dds::Topic* state = ig.GetTopic(kTopicHoseState, dds::TypeSupport(new HoseStatePubSubType));
    EXPECT_NO_THROW(ig.CreateReader(state, "hose_state_reader"));
    EXPECT_THROW(ig.CreateWriter(state, "hose_state_writer"), InputError);
  }
  {
    // the operator commands, the host does not
    Participant op(DefaultQosProfileFile(), TestDomain(40),
                   SecurityFilesFor(security, kIdentityOperator));
    EXPECT_NO_THROW(
        op.CreateWriter(op.GetTopic(kTopicSimControl, dds::TypeSupport(new SimControlPubSubType)),
                        "sim_control_writer"));
    Participant host(DefaultQosProfileFile(), TestDomain(40),
                     SecurityFilesFor(security, kIdentityHost));
    EXPECT_THROW(host.CreateWriter(
                     host.GetTopic(kTopicSimControl, dds::TypeSupport(new SimControlPubSubType)),
                     "sim_control_writer"),
                 InputError);
  }
  // another identity's permissions with this identity's certificate: refused at creation (the
  // grant names the other subject)
  std::filesystem::copy_file(dir / "operator_permissions.p7s", dir / "ig_permissions.p7s",
                             std::filesystem::copy_options::overwrite_existing);
  try {
    Participant forged(DefaultQosProfileFile(), TestDomain(40),
                       SecurityFilesFor(security, kIdentityIg));
    ADD_FAILURE() << "an identity took another identity's permissions";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node.security"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aar::node
