#include "node/dds/participant.hpp"

#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "core/app/program.hpp"

namespace aar::node {
namespace dds = eprosima::fastdds::dds;

namespace {

void LoadProfilesOnce(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(file) != 0) return;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError("node.qos_profile = " + file + ": no such file");
  }
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    throw InputError("node.qos_profile = " + file +
                     ": Fast DDS could not load this XML profile file (not valid QoS XML)");
  }
  loaded.insert(file);
}

// One file of the security folder: absolute, a regular file.
std::string SecurityFile(const std::filesystem::path& dir, const std::string& name) {
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::absolute(dir / name, ec).lexically_normal();
  if (ec || !std::filesystem::is_regular_file(file, ec)) {
    throw InputError("node.security.directory = " + dir.string() + ": " + name +
                     ": no such file (tools/make_security.sh writes it)");
  }
  return file.string();
}

void AddSecurityProperties(const SecurityFiles& files, dds::DomainParticipantQos& qos) {
  auto& p = qos.properties().properties();
  auto add = [&p](const std::string& name, const std::string& value) {
    p.emplace_back(name, value);
  };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + files.identity_ca);
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + files.certificate);
  add("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + files.private_key);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + files.permissions_ca);
  add("dds.sec.access.builtin.Access-Permissions.governance", "file://" + files.governance);
  add("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + files.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

SecurityFiles SecurityFilesFor(const SecurityConfig& security, const std::string& own_identity) {
  if (!security.enabled) return {};
  const std::string& who = security.identity.empty() ? own_identity : security.identity;
  const std::filesystem::path dir(security.directory);
  SecurityFiles f;
  f.identity_ca = SecurityFile(dir, "identity_ca.pem");
  f.permissions_ca = SecurityFile(dir, "permissions_ca.pem");
  f.governance = SecurityFile(dir, "governance.p7s");
  f.certificate = SecurityFile(dir, who + "_cert.pem");
  f.private_key = SecurityFile(dir, who + "_key.pem");
  f.permissions = SecurityFile(dir, who + "_permissions.p7s");
  return f;
}

std::string DefaultQosProfileFile() {
  // an installed program (bin/) finds the profile it was installed with in share/aar/
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share/aar/config/dds/aar_loopback.xml";
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return AAR_DEFAULT_QOS_PROFILE;
}

Participant::Participant(const NodeConfig& node, const std::string& own_identity)
    : Participant(node.qos_profile, node.domain_id, SecurityFilesFor(node.security, own_identity)) {
}

Participant::Participant(const std::string& profile_file, int domain_id,
                         const SecurityFiles& security)
    : profile_file_(profile_file.empty() ? DefaultQosProfileFile() : profile_file),
      secure_(security.enabled()) {
  LoadProfilesOnce(profile_file_);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const auto domain = static_cast<dds::DomainId_t>(domain_id);
  if (secure_) {
    // the profile's participant with the security plugins' properties added
    dds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile("aar_participant", qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw InputError("node.qos_profile = " + profile_file_ +
                       ": has no participant profile 'aar_participant'");
    }
    AddSecurityProperties(security, qos);
    participant_ = factory->create_participant(domain, qos);
  } else {
    participant_ = factory->create_participant_with_profile(domain, "aar_participant");
  }
  if (participant_ == nullptr && secure_) {
    throw InputError("node.security: Fast DDS refused the identity " + security.certificate +
                     " with " + security.permissions + " and " + security.governance +
                     " (a certificate or permissions document not signed by the CA, out of its "
                     "validity, or a grant that does not name the certificate's subject)");
  }
  if (participant_ == nullptr) {
    throw InputError("node.qos_profile = " + profile_file_ +
                     ": cannot create a participant from its profile 'aar_participant'");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create the DDS publisher or subscriber");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::GetTopic(const std::string& name, dds::TypeSupport type) {
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  if (auto* existing = dynamic_cast<dds::Topic*>(participant_->lookup_topicdescription(name))) {
    return existing;
  }
  dds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + name);
  return topic;
}

dds::DataWriter* Participant::CreateWriter(dds::Topic* topic, const std::string& profile) {
  dds::DataWriter* writer = publisher_->create_datawriter_with_profile(topic, profile);
  if (writer == nullptr && secure_) {
    throw InputError("node.security: this identity's permissions do not allow publishing " +
                     topic->get_name());
  }
  if (writer == nullptr) {
    throw InputError("node.qos_profile = " + profile_file_ + ": cannot create a writer on " +
                     topic->get_name() + " from its profile '" + profile + "'");
  }
  return writer;
}

dds::DataReader* Participant::CreateReader(dds::Topic* topic, const std::string& profile) {
  dds::DataReader* reader = subscriber_->create_datareader_with_profile(topic, profile);
  if (reader == nullptr && secure_) {
    throw InputError("node.security: this identity's permissions do not allow subscribing to " +
                     topic->get_name());
  }
  if (reader == nullptr) {
    throw InputError("node.qos_profile = " + profile_file_ + ": cannot create a reader on " +
                     topic->get_name() + " from its profile '" + profile + "'");
  }
  return reader;
}

}  // namespace aar::node
