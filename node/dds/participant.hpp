#pragma once
/// \file
/// A DDS participant of aar created entirely from XML profiles (DESIGN.md §6, STYLE.md "QoS lives
/// only in XML profiles"): the participant from profile "aar_participant", every writer and reader
/// from "<topic>_writer"/"<topic>_reader". Creation is not real-time safe and happens at start-up,
/// before any real-time priority is raised (Fast DDS threads inherit the creator's policy).

#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace aar::node {

/// Topic names of the contract (DESIGN.md §6).
inline constexpr const char* kTopicAircraftState = "aar/AircraftState";
inline constexpr const char* kTopicFrameTick = "aar/FrameTick";          ///< lock-step ticks
inline constexpr const char* kTopicSimControl = "aar/SimControl";        ///< commands
inline constexpr const char* kTopicHoseModel = "aar/HoseModel";          ///< IG description
inline constexpr const char* kTopicHoseState = "aar/HoseState";          ///< per-frame output
inline constexpr const char* kTopicCouplingEvent = "aar/CouplingEvent";  ///< docking events
inline constexpr const char* kTopicNodeHealth = "aar/NodeHealth";        ///< 1 Hz statistics

/// The shipped loopback-only profile file (shared memory + UDP on 127.0.0.1, unicast discovery):
/// share/aar/config/dds/aar_loopback.xml beside an installed program's bin/, else the source
/// tree's config/dds/aar_loopback.xml.
std::string DefaultQosProfileFile();

/// One DomainParticipant with one Publisher and one Subscriber; owns every entity it creates and
/// deletes them in reverse order on destruction.
class Participant {
 public:
  /// Loads `profile_file` (once per process) and creates the participant on `domain_id`.
  /// Throws aar::InputError naming node.qos_profile and the file when the profile cannot be
  /// loaded or used (bad input: exit code 2).
  Participant(const std::string& profile_file, int domain_id);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Registers `type` (once per type name) and creates or returns the topic `name`.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);

  /// Creates a writer on `topic` from XML profile `profile` (e.g. "hose_state_writer").
  eprosima::fastdds::dds::DataWriter* CreateWriter(eprosima::fastdds::dds::Topic* topic,
                                                   const std::string& profile);

  /// Creates a reader on `topic` from XML profile `profile` (e.g. "hose_state_reader").
  eprosima::fastdds::dds::DataReader* CreateReader(eprosima::fastdds::dds::Topic* topic,
                                                   const std::string& profile);

  /// The underlying participant.
  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

 private:
  std::string profile_file_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace aar::node
