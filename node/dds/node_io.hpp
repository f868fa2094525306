#pragma once
/// \file
/// The DDS side of aar_node: readers whose listeners (Fast DDS threads, not real time) take
/// AircraftState, FrameTick and SimControl samples into preallocated storage and queue them for the
/// loop, and a publisher thread that drains the loop's output queues and writes HoseState,
/// NodeHealth (with NodeHealth2) and CouplingEvent. The loop thread never calls a DDS function. Not
/// real-time safe itself.

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "core/config/config.hpp"
#include "node/dds/participant.hpp"
#include "node/loop/node_loop.hpp"

namespace aar::node {

/// The latest outputs seen by the publisher thread (for a status display).
struct PublishedView {
  bool have_state = false;           ///< a HoseState has been published
  HoseStateRecord state;             ///< the latest one
  bool have_health = false;          ///< a NodeHealth has been published
  HealthRecord health;               ///< the latest one
  std::uint64_t states_written = 0;  ///< HoseState samples written [-]
  std::uint64_t events_written = 0;  ///< CouplingEvent samples written [-]
  std::uint64_t health_written = 0;  ///< NodeHealth (and NodeHealth2) samples written [-]
};

/// Readers, writers and the publisher thread of one node.
class NodeIo {
 public:
  /// Creates every reader and writer on `participant` (which must outlive this object) from the
  /// XML profiles, wired to `queues`. Throws std::runtime_error. Not real-time safe.
  NodeIo(Participant& participant, const Config& config, LoopQueues& queues);
  ~NodeIo();
  NodeIo(const NodeIo&) = delete;
  NodeIo& operator=(const NodeIo&) = delete;

  /// Writes the HoseModel (reliable, transient local: late joiners get it). Not real-time safe.
  void PublishModel(const HoseDescriptionData& description, const Vec3& p_DC_D);

  /// Starts the publisher thread.
  void Start();
  /// Stops it after writing what is queued.
  void Stop();

  /// A copy of the latest published outputs (takes a mutex: not for the loop thread).
  [[nodiscard]] PublishedView View() const;

 private:
  class AircraftListener;
  class TickListener;
  class ControlListener;
  void PublisherMain();
  bool DrainOnce();

  Participant& participant_;
  LoopQueues& queues_;
  std::uint32_t hose_id_;
  std::uint32_t node_id_;
  std::unique_ptr<AircraftListener> aircraft_listener_;
  std::unique_ptr<TickListener> tick_listener_;
  std::unique_ptr<ControlListener> control_listener_;
  eprosima::fastdds::dds::DataReader* aircraft_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* tick_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* control_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* model_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* health_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* health2_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* event_writer_ = nullptr;

  std::atomic<bool> stop_{false};
  std::thread thread_;
  mutable std::mutex view_mutex_;
  PublishedView view_;
  struct Samples;
  std::unique_ptr<Samples> samples_;  // preallocated DDS samples of the publisher thread
};

}  // namespace aar::node
