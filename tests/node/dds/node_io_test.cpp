#include "node/dds/node_io.hpp"

#include <array>
#include <chrono>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "tests/support/test_config.hpp"
#include "tests/support/test_domain.hpp"

namespace aar::node {
namespace {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using aar::test::TestDomain;

// bounds a failing run only: discovery over loopback takes well under a second
constexpr auto kWaitTimeout = std::chrono::seconds(10);

template <class Pred>
bool WaitFor(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + kWaitTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

/// A type support under AircraftState's name that writes payloads of an unknown CDR
/// encapsulation (kind 7), which the generated deserialiser refuses by throwing: what a
/// malformed or hostile packet puts in front of the node's reader.
class MalformedAircraftStateType : public dds::TopicDataType {
 public:
  static constexpr std::uint32_t kPayloadBytes = 16;  // encapsulation and a few bytes

  MalformedAircraftStateType() {
    setName(AircraftStatePubSubType().getName());
    m_typeSize = kPayloadBytes + 4;
    m_isGetKeyDefined = true;  // the topic is keyed: the reader's kind must match
  }
  bool serialize(void* /*data*/, rtps::SerializedPayload_t* payload) override {
    std::memset(payload->data, 0, kPayloadBytes);
    payload->data[1] = 7;  // encapsulation kind: neither CDR_BE (0) nor CDR_LE (1)
    payload->length = kPayloadBytes;
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* /*payload*/, void* /*data*/) override {
    return false;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* /*data*/) override {
    return [] { return kPayloadBytes; };
  }
  void* createData() override { return new std::array<char, kPayloadBytes>{}; }
  void deleteData(void* data) override {
    delete static_cast<std::array<char, kPayloadBytes>*>(data);
  }
  bool getKey(void* /*data*/, rtps::InstanceHandle_t* handle, bool /*force_md5*/) override {
    *handle = rtps::InstanceHandle_t();
    handle->value[0] = 0x42;
    return true;
  }
};

TEST(NodeIo, AnUndecodableAircraftStateIsCountedAndTheReaderGoesOn) {
  const int domain = TestDomain(43);
  Participant node_side(DefaultQosProfileFile(), domain);
  LoopQueues queues;
  NodeIo io(node_side, test::TestConfig(), queues);

  Participant hostile(DefaultQosProfileFile(), domain);
  dds::DataWriter* bad = hostile.CreateWriter(
      hostile.GetTopic(kTopicAircraftState, dds::TypeSupport(new MalformedAircraftStateType)),
      "aircraft_state_writer");
  Participant host(DefaultQosProfileFile(), domain);
  dds::DataWriter* good = host.CreateWriter(
      host.GetTopic(kTopicAircraftState, dds::TypeSupport(new AircraftStatePubSubType)),
      "aircraft_state_writer");
  auto matched = [](dds::DataWriter* w) {
    return WaitFor([w] {
      dds::PublicationMatchedStatus st;
      w->get_publication_matched_status(st);
      return st.current_count > 0;
    });
  };
  ASSERT_TRUE(matched(bad));
  ASSERT_TRUE(matched(good));

  std::array<char, MalformedAircraftStateType::kPayloadBytes> garbage{};
  ASSERT_TRUE(bad->write(garbage.data()));
  ASSERT_TRUE(WaitFor([&] { return queues.inputs_dropped.load() >= 1; }));

  // the node is alive and its reader still delivers a good host's samples
  AircraftState state;
  state.aircraft_id(1);
  state.sequence_number(1);
  state.true_airspeed_mps(110.0);
  ASSERT_TRUE(good->write(&state));
  AircraftSample taken;
  ASSERT_TRUE(WaitFor([&] { return queues.inputs.TryPop(taken); }));
  EXPECT_EQ(taken.id, 1u);
  EXPECT_EQ(taken.true_airspeed_mps, 110.0);
}

}  // namespace
}  // namespace aar::node
