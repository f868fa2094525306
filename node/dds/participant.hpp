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

#include "core/config/config.hpp"

namespace aar::node {

/// Topic names of the contract (DESIGN.md §6).
inline constexpr const char* kTopicAircraftState = "aar/AircraftState";
inline constexpr const char* kTopicFrameTick = "aar/FrameTick";          ///< lock-step ticks
inline constexpr const char* kTopicSimControl = "aar/SimControl";        ///< commands
inline constexpr const char* kTopicHoseModel = "aar/HoseModel";          ///< IG description
inline constexpr const char* kTopicHoseState = "aar/HoseState";          ///< per-frame output
inline constexpr const char* kTopicCouplingEvent = "aar/CouplingEvent";  ///< docking events
inline constexpr const char* kTopicNodeHealth = "aar/NodeHealth";        ///< 1 Hz statistics
/// NodeHealth's second version (its fields and the docking history), beside aar/NodeHealth.
inline constexpr const char* kTopicNodeHealth2 = "aar/NodeHealth2";

/// The shipped loopback-only profile file (shared memory + UDP on 127.0.0.1, unicast discovery):
/// share/aar/config/dds/aar_loopback.xml beside an installed program's bin/, else the source
/// tree's config/dds/aar_loopback.xml.
std::string DefaultQosProfileFile();

/// The identities of the programs under DDS-Security (tools/make_security.sh issues one each).
inline constexpr const char* kIdentityNode = "node";          ///< aar_node
inline constexpr const char* kIdentityHost = "host";          ///< aar_player, a host simulator
inline constexpr const char* kIdentityIg = "ig";              ///< aar_ig, aar_recorder: read only
inline constexpr const char* kIdentityOperator = "operator";  ///< aar_control

/// The files of one participant's identity under DDS-Security (absolute paths); all empty when
/// security is off.
struct SecurityFiles {
  std::string identity_ca;     ///< CA certificate that signs identities (PEM)
  std::string permissions_ca;  ///< CA certificate that signs governance and permissions (PEM)
  std::string governance;      ///< signed governance document (S/MIME)
  std::string certificate;     ///< this identity's certificate (PEM)
  std::string private_key;     ///< this identity's private key (PEM, unencrypted)
  std::string permissions;     ///< this identity's signed permissions document (S/MIME)

  /// True when the participant is to be secure.
  [[nodiscard]] bool enabled() const { return !certificate.empty(); }
};

/// The files `security` names for identity `security.identity`, or `own_identity` when that is
/// empty; nothing when security is off. Throws aar::InputError naming node.security.directory
/// and the file when one is missing or not a regular file (bad input: exit code 2).
SecurityFiles SecurityFilesFor(const SecurityConfig& security, const std::string& own_identity);

/// One DomainParticipant with one Publisher and one Subscriber; owns every entity it creates and
/// deletes them in reverse order on destruction.
class Participant {
 public:
  /// Loads `profile_file` (once per process) and creates the participant on `domain_id`, with
  /// the builtin DDS-Security plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) on `security`'s
  /// files when it is enabled. Throws aar::InputError naming node.qos_profile and the file when
  /// the profile cannot be loaded or used, or naming node.security when the security files are
  /// refused (bad input: exit code 2).
  Participant(const std::string& profile_file, int domain_id, const SecurityFiles& security = {});

  /// The participant of a program whose own identity is `own_identity` (kIdentity*), as the
  /// configuration's node section says: profile, domain and security.
  Participant(const NodeConfig& node, const std::string& own_identity);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Registers `type` (once per type name) and creates or returns the topic `name`.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);

  /// Creates a writer on `topic` from XML profile `profile` (e.g. "hose_state_writer"). Throws
  /// aar::InputError when it cannot be created (under DDS-Security: when the identity's
  /// permissions do not allow publishing the topic).
  eprosima::fastdds::dds::DataWriter* CreateWriter(eprosima::fastdds::dds::Topic* topic,
                                                   const std::string& profile);

  /// Creates a reader on `topic` from XML profile `profile` (e.g. "hose_state_reader").
  eprosima::fastdds::dds::DataReader* CreateReader(eprosima::fastdds::dds::Topic* topic,
                                                   const std::string& profile);

  /// The underlying participant.
  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

 private:
  std::string profile_file_;
  bool secure_ = false;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace aar::node
