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

}  // namespace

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

Participant::Participant(const std::string& profile_file, int domain_id)
    : profile_file_(profile_file.empty() ? DefaultQosProfileFile() : profile_file) {
  LoadProfilesOnce(profile_file_);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant_with_profile(static_cast<dds::DomainId_t>(domain_id),
                                                          "aar_participant");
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
  if (writer == nullptr) {
    throw InputError("node.qos_profile = " + profile_file_ + ": cannot create a writer on " +
                     topic->get_name() + " from its profile '" + profile + "'");
  }
  return writer;
}

dds::DataReader* Participant::CreateReader(dds::Topic* topic, const std::string& profile) {
  dds::DataReader* reader = subscriber_->create_datareader_with_profile(topic, profile);
  if (reader == nullptr) {
    throw InputError("node.qos_profile = " + profile_file_ + ": cannot create a reader on " +
                     topic->get_name() + " from its profile '" + profile + "'");
  }
  return reader;
}

}  // namespace aar::node
