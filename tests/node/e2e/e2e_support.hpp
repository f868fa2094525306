#pragma once
/// \file
/// Shared pieces of the end-to-end tests: the programs' paths and command lines, a scratch
/// folder, a CSV reader, and an in-process host that publishes aircraft states over DDS
/// (straight and level flight, or whatever a test writes). Everything runs on the loopback-only
/// profile; each test uses its own DDS domain so that tests cannot hear each other.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/config/config.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "tests/support/test_config.hpp"
#include "tests/support/test_domain.hpp"

namespace aar::test::e2e {

/// The shipped configuration.
inline std::string DefaultConfigPath() { return test::TestConfigPath(); }

/// A fresh scratch folder for one test.
inline std::filesystem::path ScratchDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("aar_e2e_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// aar_node's command line for domain `domain` with extra --set overrides.
inline std::vector<std::string> NodeCommand(int domain, const std::vector<std::string>& sets) {
  std::vector<std::string> a = {
      AAR_NODE_EXE, "--config", DefaultConfigPath(),
      "--quiet",    "--set",    "node.domain_id=" + std::to_string(domain)};
  for (const std::string& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

/// aar_recorder's command line.
inline std::vector<std::string> RecorderCommand(int domain, const std::filesystem::path& out,
                                                int points = 0) {
  return {AAR_RECORDER_EXE,       "--out",    out.string(),          "--domain",
          std::to_string(domain), "--points", std::to_string(points)};
}

/// A CSV file with a header row.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// Column index of `name` (throws when missing).
  [[nodiscard]] std::size_t Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error("no column " + name);
  }
  /// Value of row `r`, column `name`, as a double (exact for %.17g text).
  [[nodiscard]] double D(std::size_t r, const std::string& name) const {
    return std::strtod(rows.at(r).at(Col(name)).c_str(), nullptr);
  }
  /// As an unsigned integer.
  [[nodiscard]] unsigned long long U(std::size_t r, const std::string& name) const {
    return std::strtoull(rows.at(r).at(Col(name)).c_str(), nullptr, 10);
  }
};

/// Reads `path` (empty Csv when missing).
inline Csv ReadCsv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) {
    if (!line.empty()) csv.rows.push_back(split(line));
  }
  return csv;
}

/// Polls `done` every 10 ms until it holds or `timeout_s` [s] has passed; whether it held.
template <class Predicate>
bool WaitUntil(double timeout_s, Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// A host simulator in the test process: writes AircraftState samples on `domain`.
class Host {
 public:
  /// A host on `domain`, secure when `security` names files.
  explicit Host(int domain, const node::SecurityFiles& security = {})
      : participant_(node::DefaultQosProfileFile(), domain, security),
        writer_(participant_.CreateWriter(
            participant_.GetTopic(
                node::kTopicAircraftState,
                eprosima::fastdds::dds::TypeSupport(new ::aar::AircraftStatePubSubType)),
            "aircraft_state_writer")) {}

  /// Writes one sample.
  void Write(const node::AircraftSample& s) {
    node::ToAircraftState(s, state_);
    writer_->write(&state_);
  }

  /// Writes one sample as given (a hostile host may put anything in any field).
  void WriteRaw(::aar::AircraftState& state) { writer_->write(&state); }

  /// Waits up to `timeout_s` for a reader (the node's) to match the writer; false if none did.
  /// On a DDS-Security network the match follows the participants' handshake and the crypto
  /// tokens of both endpoints, which can take seconds on a loaded machine.
  bool WaitForReader(double timeout_s) {
    return WaitUntil(timeout_s, [this] {
      eprosima::fastdds::dds::PublicationMatchedStatus status;
      writer_->get_publication_matched_status(status);
      return status.current_count > 0;
    });
  }

  /// The participant (for more entities).
  node::Participant& participant() { return participant_; }

 private:
  node::Participant participant_;
  eprosima::fastdds::dds::DataWriter* writer_;
  ::aar::AircraftState state_;
};

/// Waits up to `timeout_s` for a writer to match `reader`; false if none did (see
/// Host::WaitForReader).
inline bool WaitForWriter(eprosima::fastdds::dds::DataReader* reader, double timeout_s) {
  return WaitUntil(timeout_s, [reader] {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    return status.current_count > 0;
  });
}

/// The tanker of the default configuration in straight and level flight at time t [s]:
/// heading north at the configured true airspeed, pitched by the angle of attack.
inline node::AircraftSample LevelTanker(double t, std::uint64_t sequence, std::uint32_t id = 1) {
  const Config c;
  node::AircraftSample s;
  s.id = id;
  s.role = node::AircraftRole::kTanker;
  s.sim_time_s = t;
  s.sequence = sequence;
  const double v = c.flight.true_airspeed_mps;
  s.p_WB = Vec3(v * t, 0.0, -c.flight.altitude_m);
  s.v_WB = Vec3(v, 0.0, 0.0);
  s.q_WB = Quat(Eigen::AngleAxisd(0.05, Vec3::UnitY()));
  s.true_airspeed_mps = v;
  s.alpha_rad = 0.05;
  s.pressure_altitude_m = c.flight.altitude_m;
  return s;
}

}  // namespace aar::test::e2e
