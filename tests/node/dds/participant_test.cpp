#include "node/dds/participant.hpp"

#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/program.hpp"
#include "tests/support/test_domain.hpp"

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

}  // namespace
}  // namespace aar::node
