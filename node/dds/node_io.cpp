#include "node/dds/node_io.hpp"

#include <semaphore.h>
#include <time.h>

#include <algorithm>
#include <iterator>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "node/dds/convert.hpp"
#include "node/rt/periodic_schedule.hpp"

namespace aar::node {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kPublisherWaitNs = 100'000'000;  // re-check stop while idle [ns]

std::int64_t ToNs(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * kNsPerS + static_cast<std::int64_t>(t.nanosec());
}

// the 16 bytes of a writer's GUID: its participant prefix, then its entity id
WriterGuid GuidOf(const eprosima::fastrtps::rtps::GUID_t& guid) {
  WriterGuid out{};
  const auto& prefix = guid.guidPrefix.value;
  const auto& entity = guid.entityId.value;
  std::copy(std::begin(prefix), std::end(prefix), out.begin());
  std::copy(std::begin(entity), std::end(entity), out.begin() + sizeof prefix);
  return out;
}

}  // namespace

/// Takes AircraftState samples into one reused sample and queues them for the loop. Fast DDS may
/// call it from several receive threads (one per transport), hence the producer-side mutex.
class NodeIo::AircraftListener : public dds::DataReaderListener {
 public:
  explicit AircraftListener(LoopQueues& queues) : queues_(queues) {}
  void on_data_available(dds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    while (reader->take_next_sample(&sample_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data) continue;
      AircraftSample s = FromAircraftState(sample_, ToNs(info_.source_timestamp), MonotonicNowNs());
      s.writer = GuidOf(info_.sample_identity.writer_guid());
      if (!queues_.inputs.TryPush(s)) queues_.inputs_dropped.fetch_add(1);
    }
  }

 private:
  LoopQueues& queues_;
  std::mutex mutex_;
  ::aar::AircraftState sample_;
  dds::SampleInfo info_;
};

/// Takes FrameTick samples and queues them for the loop (lock-step).
class NodeIo::TickListener : public dds::DataReaderListener {
 public:
  explicit TickListener(LoopQueues& queues) : queues_(queues) {}
  void on_data_available(dds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    while (reader->take_next_sample(&sample_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data) continue;
      if (queues_.ticks.TryPush(TickRecord{sample_.frame(), sample_.sim_time_s()})) {
        sem_post(&queues_.tick_posted);
      }
    }
  }

 private:
  LoopQueues& queues_;
  std::mutex mutex_;
  ::aar::FrameTick sample_;
  dds::SampleInfo info_;
};

/// Takes SimControl samples of this node's hose and queues them for the loop; commands for other
/// hoses are not this node's, and unknown commands are counted as rejected by the loop's peer.
class NodeIo::ControlListener : public dds::DataReaderListener {
 public:
  ControlListener(LoopQueues& queues, std::uint32_t hose_id) : queues_(queues), hose_id_(hose_id) {}
  void on_data_available(dds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    while (reader->take_next_sample(&sample_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data || sample_.hose_id() != hose_id_) continue;
      ControlRecord record;
      if (!FromSimControl(sample_, record) || !queues_.controls.TryPush(record)) {
        queues_.controls_dropped.fetch_add(1);
      }
    }
  }

 private:
  LoopQueues& queues_;
  std::uint32_t hose_id_;
  std::mutex mutex_;
  ::aar::SimControl sample_;
  dds::SampleInfo info_;
};

struct NodeIo::Samples {
  HoseStateRecord state_record;
  HealthRecord health_record;
  EventRecord event_record;
  ::aar::HoseState state;
  ::aar::NodeHealth health;
  ::aar::CouplingEvent event;
};

NodeIo::NodeIo(Participant& participant, const Config& config, LoopQueues& queues)
    : participant_(participant),
      queues_(queues),
      hose_id_(static_cast<std::uint32_t>(config.node.hose_id)),
      node_id_(static_cast<std::uint32_t>(config.node.node_id)),
      aircraft_listener_(std::make_unique<AircraftListener>(queues)),
      tick_listener_(std::make_unique<TickListener>(queues)),
      control_listener_(std::make_unique<ControlListener>(queues, hose_id_)),
      samples_(std::make_unique<Samples>()) {
  Participant& p = participant_;
  state_writer_ =
      p.CreateWriter(p.GetTopic(kTopicHoseState, dds::TypeSupport(new ::aar::HoseStatePubSubType)),
                     "hose_state_writer");
  model_writer_ =
      p.CreateWriter(p.GetTopic(kTopicHoseModel, dds::TypeSupport(new ::aar::HoseModelPubSubType)),
                     "hose_model_writer");
  health_writer_ = p.CreateWriter(
      p.GetTopic(kTopicNodeHealth, dds::TypeSupport(new ::aar::NodeHealthPubSubType)),
      "node_health_writer");
  event_writer_ = p.CreateWriter(
      p.GetTopic(kTopicCouplingEvent, dds::TypeSupport(new ::aar::CouplingEventPubSubType)),
      "coupling_event_writer");
  aircraft_reader_ = p.CreateReader(
      p.GetTopic(kTopicAircraftState, dds::TypeSupport(new ::aar::AircraftStatePubSubType)),
      "aircraft_state_reader");
  tick_reader_ =
      p.CreateReader(p.GetTopic(kTopicFrameTick, dds::TypeSupport(new ::aar::FrameTickPubSubType)),
                     "frame_tick_reader");
  control_reader_ = p.CreateReader(
      p.GetTopic(kTopicSimControl, dds::TypeSupport(new ::aar::SimControlPubSubType)),
      "sim_control_reader");
  aircraft_reader_->set_listener(aircraft_listener_.get());
  tick_reader_->set_listener(tick_listener_.get());
  control_reader_->set_listener(control_listener_.get());
}

NodeIo::~NodeIo() {
  Stop();
  // the readers outlive this object (the participant owns them): detach the listeners first
  aircraft_reader_->set_listener(nullptr);
  tick_reader_->set_listener(nullptr);
  control_reader_->set_listener(nullptr);
}

void NodeIo::PublishModel(const HoseDescriptionData& description, const Vec3& p_DC_D) {
  auto model = std::make_unique<::aar::HoseModel>();
  ToHoseModel(description, hose_id_, p_DC_D, *model);
  if (!model_writer_->write(model.get())) {
    throw std::runtime_error("cannot write the HoseModel");
  }
}

void NodeIo::Start() {
  stop_.store(false);
  thread_ = std::thread([this] { PublisherMain(); });
}

void NodeIo::Stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  sem_post(&queues_.output_posted);
  thread_.join();
}

PublishedView NodeIo::View() const {
  const std::lock_guard<std::mutex> lock(view_mutex_);
  return view_;
}

bool NodeIo::DrainOnce() {
  Samples& s = *samples_;
  bool any = false;
  while (queues_.states.TryPop(s.state_record)) {
    ToHoseState(s.state_record, hose_id_, s.state);
    state_writer_->write(&s.state);
    const std::lock_guard<std::mutex> lock(view_mutex_);
    view_.have_state = true;
    view_.state = s.state_record;
    ++view_.states_written;
    any = true;
  }
  while (queues_.events.TryPop(s.event_record)) {
    ToCouplingEvent(s.event_record, hose_id_, s.event);
    event_writer_->write(&s.event);
    const std::lock_guard<std::mutex> lock(view_mutex_);
    ++view_.events_written;
    any = true;
  }
  while (queues_.health.TryPop(s.health_record)) {
    ToNodeHealth(s.health_record, node_id_, s.health);
    health_writer_->write(&s.health);
    const std::lock_guard<std::mutex> lock(view_mutex_);
    view_.have_health = true;
    view_.health = s.health_record;
    ++view_.health_written;
    any = true;
  }
  return any;
}

void NodeIo::PublisherMain() {
  while (!stop_.load()) {
    timespec until{};
    clock_gettime(CLOCK_REALTIME, &until);
    const std::int64_t total = static_cast<std::int64_t>(until.tv_nsec) + kPublisherWaitNs;
    until.tv_sec += static_cast<time_t>(total / kNsPerS);
    until.tv_nsec = static_cast<long>(total % kNsPerS);
    sem_timedwait(&queues_.output_posted, &until);
    DrainOnce();
  }
  DrainOnce();
}

}  // namespace aar::node
