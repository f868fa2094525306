#pragma once
/// \file
/// What the Cyclone DDS peers of the interoperability tests share: a participant on a domain
/// configured from a Cyclone XML file (config/dds/cyclone_loopback.xml), reader and writer QoS
/// equal to those of aar's Fast DDS profiles (config/dds/aar_loopback.xml), the clocks, and the
/// level flight both the host peer and its test compute. Eclipse Cyclone DDS 0.10, its C API and
/// the types its own idlc generates from idl/aar.idl; no Fast DDS and no aar library.

#include <dds/dds.h>
#include <time.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cyclone/aar.h"

namespace aar::interop {

/// Topic names of the contract (as node/dds/participant.hpp).
inline constexpr const char* kTopicAircraftState = "aar/AircraftState";
inline constexpr const char* kTopicFrameTick = "aar/FrameTick";
inline constexpr const char* kTopicHoseModel = "aar/HoseModel";
inline constexpr const char* kTopicHoseState = "aar/HoseState";
inline constexpr const char* kTopicNodeHealth = "aar/NodeHealth";

/// Exit codes of the peers.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    ///< a timeout or a DDS error
inline constexpr int kExitBadInput = 2;  ///< command line or configuration file

/// CLOCK_MONOTONIC now [ns].
inline std::int64_t MonotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// CLOCK_REALTIME now [ns since epoch] (the clock of DDS source timestamps).
inline std::int64_t WallClockNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// Throws std::runtime_error naming `what` when a Cyclone call returned an error.
inline dds_entity_t Check(dds_entity_t result, const std::string& what) {
  if (result < 0) throw std::runtime_error(what + ": " + dds_strretcode(result));
  return result;
}

/// A Cyclone participant on `domain_id` configured by the XML file `config_file`; deletes the
/// domain and everything in it on destruction.
class CycloneParticipant {
 public:
  CycloneParticipant(const std::string& config_file, int domain_id) {
    std::ifstream in(config_file);
    if (!in) throw std::invalid_argument(config_file + ": cannot read this file");
    std::stringstream text;
    text << in.rdbuf();
    const auto domain = static_cast<dds_domainid_t>(domain_id);
    domain_ = dds_create_domain(domain, text.str().c_str());
    if (domain_ < 0) {
      throw std::invalid_argument(
          config_file + ": Cyclone DDS refuses this configuration: " + dds_strretcode(domain_));
    }
    participant_ = Check(dds_create_participant(domain, nullptr, nullptr), "participant");
  }
  ~CycloneParticipant() { dds_delete(domain_); }
  CycloneParticipant(const CycloneParticipant&) = delete;
  CycloneParticipant& operator=(const CycloneParticipant&) = delete;

  /// The topic `name` of type `descriptor`.
  dds_entity_t Topic(const dds_topic_descriptor_t* descriptor, const char* name) {
    return Check(dds_create_topic(participant_, descriptor, name, nullptr, nullptr), name);
  }
  /// The participant entity.
  [[nodiscard]] dds_entity_t get() const { return participant_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

/// QoS of aar's profiles: best effort, volatile, keep last 1 (AircraftState, HoseState,
/// NodeHealth).
inline dds_qos_t* BestEffortQos() {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

/// Reliable, keep last `depth`, transient local or volatile (HoseModel: 1, transient local;
/// FrameTick: 64, volatile).
inline dds_qos_t* ReliableQos(int depth, bool transient_local) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(q,
                      transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

/// Straight and level tanker flight at time `t` [s]: heading north at `tas_mps` [m/s] at
/// `altitude_m` [m], pitched up by the angle of attack `alpha_rad` [rad]; the same numbers bit
/// for bit wherever this is compiled (plain arithmetic and one cos and sin).
inline aar_AircraftState LevelTanker(std::uint32_t id, double t, std::uint64_t sequence,
                                     double tas_mps, double altitude_m, double alpha_rad) {
  aar_AircraftState s{};
  s.aircraft_id = id;
  s.role = aar_ROLE_TANKER;
  s.sim_time_s = t;
  s.sequence_number = sequence;
  s.p_WB_m = {tas_mps * t, 0.0, -altitude_m};
  s.v_WB_mps = {tas_mps, 0.0, 0.0};
  s.a_WB_mps2 = {0.0, 0.0, 0.0};
  s.q_WB = {std::cos(0.5 * alpha_rad), 0.0, std::sin(0.5 * alpha_rad), 0.0};  // about y_B
  s.w_WB_B_radps = {0.0, 0.0, 0.0};
  s.true_airspeed_mps = tas_mps;
  s.alpha_rad = alpha_rad;
  s.beta_rad = 0.0;
  s.pressure_altitude_m = altitude_m;
  return s;
}

}  // namespace aar::interop
