/// \file
/// A host simulator written against Eclipse Cyclone DDS 0.10 only (its C API and its own idlc
/// types of idl/aar.idl): drives aar_node in lock-step. It waits for the node's NodeHealth (the
/// node has had no sample yet), then for each of --frames frames writes the tanker's
/// AircraftState followed by a FrameTick and waits for the node's HoseState of that frame; at
/// the end it waits for a NodeHealth that counts every frame. Writes summary.json (statuses,
/// counts, the NodeHealth before and after) and last_state.txt (the last HoseState's
/// coefficients and basket position, %.17g) into --out. Exit codes: 0 ok, 1 timeout or DDS
/// error, 2 bad input.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "tests/interop/cyclone_peer.hpp"

namespace aar::interop {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kDiscoveryTimeoutNs = 20 * kNsPerS;  // all endpoints matched [ns]
constexpr std::int64_t kHealthTimeoutNs = 5 * kNsPerS;      // NodeHealth comes at 1 Hz [ns]
constexpr std::int64_t kFrameTimeoutNs = 2 * kNsPerS;       // one lock-step frame [ns]
constexpr auto kPoll = std::chrono::microseconds(200);

struct Options {
  std::string config;
  std::string out;
  int domain = -1;
  int frames = 0;
  double rate_hz = 0.0;
  double tas_mps = 0.0;
  double altitude_m = 0.0;
  double alpha_rad = 0.0;
  std::uint32_t tanker_id = 1;
};

bool Parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--config") {
      o.config = value;
    } else if (key == "--out") {
      o.out = value;
    } else if (key == "--domain") {
      o.domain = std::atoi(value);
    } else if (key == "--frames") {
      o.frames = std::atoi(value);
    } else if (key == "--rate") {
      o.rate_hz = std::atof(value);
    } else if (key == "--tas") {
      o.tas_mps = std::atof(value);
    } else if (key == "--altitude") {
      o.altitude_m = std::atof(value);
    } else if (key == "--alpha") {
      o.alpha_rad = std::atof(value);
    } else if (key == "--tanker-id") {
      o.tanker_id = static_cast<std::uint32_t>(std::atoi(value));
    } else {
      std::fprintf(stderr, "cyclone_host_peer: unknown option %s\n", key.c_str());
      return false;
    }
  }
  if (o.config.empty() || o.out.empty() || o.domain < 0 || o.domain > 232 || o.frames < 1 ||
      !(o.rate_hz > 0.0) || !(o.tas_mps > 0.0)) {
    std::fprintf(
        stderr,
        "usage: cyclone_host_peer --config FILE --out DIR --domain ID --frames N --rate HZ "
        "--tas MPS --altitude M --alpha RAD [--tanker-id ID]\n");
    return false;
  }
  return true;
}

/// Waits until `entity`'s publication or subscription is matched by at least one peer.
bool WaitMatched(dds_entity_t writer_or_reader, bool is_writer, std::int64_t deadline_ns) {
  while (MonotonicNs() < deadline_ns) {
    std::uint32_t count = 0;
    if (is_writer) {
      dds_publication_matched_status_t st{};
      dds_get_publication_matched_status(writer_or_reader, &st);
      count = st.current_count;
    } else {
      dds_subscription_matched_status_t st{};
      dds_get_subscription_matched_status(writer_or_reader, &st);
      count = st.current_count;
    }
    if (count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// Takes one sample of type T from `reader` into `out`; true when one was valid.
template <class T>
bool TakeOne(dds_entity_t reader, T& out) {
  void* samples[1] = {&out};
  dds_sample_info_t info[1];
  const dds_return_t n = dds_take(reader, samples, info, 1, 1);
  return n > 0 && info[0].valid_data;
}

int Run(const Options& o) {
  CycloneParticipant p(o.config, o.domain);
  dds_qos_t* best_effort = BestEffortQos();
  dds_qos_t* reliable = ReliableQos(64, false);
  const dds_entity_t state_writer =
      Check(dds_create_writer(p.get(), p.Topic(&aar_AircraftState_desc, kTopicAircraftState),
                              best_effort, nullptr),
            "AircraftState writer");
  const dds_entity_t tick_writer = Check(
      dds_create_writer(p.get(), p.Topic(&aar_FrameTick_desc, kTopicFrameTick), reliable, nullptr),
      "FrameTick writer");
  const dds_entity_t hose_reader =
      Check(dds_create_reader(p.get(), p.Topic(&aar_HoseState_desc, kTopicHoseState), best_effort,
                              nullptr),
            "HoseState reader");
  const dds_entity_t health_reader =
      Check(dds_create_reader(p.get(), p.Topic(&aar_NodeHealth_desc, kTopicNodeHealth), best_effort,
                              nullptr),
            "NodeHealth reader");
  dds_delete_qos(best_effort);
  dds_delete_qos(reliable);

  const std::int64_t discovery_deadline = MonotonicNs() + kDiscoveryTimeoutNs;
  if (!WaitMatched(state_writer, true, discovery_deadline) ||
      !WaitMatched(tick_writer, true, discovery_deadline) ||
      !WaitMatched(hose_reader, false, discovery_deadline) ||
      !WaitMatched(health_reader, false, discovery_deadline)) {
    std::fprintf(stderr, "cyclone_host_peer: the node's endpoints were not matched\n");
    return kExitFailed;
  }

  // before any sample: the node reports that it waits
  aar_NodeHealth health_before{};
  bool have_before = false;
  for (const std::int64_t until = MonotonicNs() + kHealthTimeoutNs;
       !have_before && MonotonicNs() < until;) {
    have_before = TakeOne(health_reader, health_before);
    if (!have_before) std::this_thread::sleep_for(kPoll);
  }
  if (!have_before) {
    std::fprintf(stderr, "cyclone_host_peer: no NodeHealth before the first sample\n");
    return kExitFailed;
  }

  // lock-step: state, tick, then the node's HoseState of that frame
  const double dt = 1.0 / o.rate_hz;
  int states = 0;
  int running = 0;
  int answered = 0;
  aar_HoseState hose{};
  aar_HoseState last{};
  for (int k = 0; k < o.frames; ++k) {
    const double t = k * dt;
    const aar_AircraftState s = LevelTanker(o.tanker_id, t, static_cast<std::uint64_t>(k) + 1,
                                            o.tas_mps, o.altitude_m, o.alpha_rad);
    Check(dds_write(state_writer, &s), "AircraftState write");
    const aar_FrameTick tick{static_cast<std::uint64_t>(k), t};
    Check(dds_write(tick_writer, &tick), "FrameTick write");
    bool got = false;
    for (const std::int64_t until = MonotonicNs() + kFrameTimeoutNs;
         !got && MonotonicNs() < until;) {
      while (TakeOne(hose_reader, hose)) {
        ++states;
        if (hose.status == aar_MODEL_RUNNING) ++running;
        last = hose;
        if (hose.frame == static_cast<std::uint64_t>(k) + 1) got = true;
      }
      if (!got) std::this_thread::sleep_for(kPoll);
    }
    if (got) ++answered;
  }

  // a NodeHealth that counts every frame
  aar_NodeHealth health_after{};
  bool have_after = false;
  for (const std::int64_t until = MonotonicNs() + kHealthTimeoutNs;
       !have_after && MonotonicNs() < until;) {
    aar_NodeHealth h{};
    if (TakeOne(health_reader, h) && h.frames == static_cast<std::uint64_t>(o.frames)) {
      health_after = h;
      have_after = true;
    } else {
      std::this_thread::sleep_for(kPoll);
    }
  }

  std::filesystem::create_directories(o.out);
  std::FILE* f = std::fopen((std::filesystem::path(o.out) / "summary.json").c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "cyclone_host_peer: %s: cannot write summary.json\n", o.out.c_str());
    return kExitBadInput;
  }
  unsigned long long rejected = 0;
  for (std::uint64_t r : health_after.rejected_by_reason) rejected += r;
  std::fprintf(
      f,
      "{\"frames\": %d, \"answered\": %d, \"states\": %d, \"running\": %d,\n"
      " \"health_before\": {\"status\": %d, \"frames\": %llu, \"samples_accepted\": %llu},\n"
      " \"health_after\": {\"found\": %s, \"status\": %d, \"frames\": %llu,"
      " \"samples_accepted\": %llu, \"rejected\": %llu},\n"
      " \"last_frame\": %llu}\n",
      o.frames, answered, states, running, static_cast<int>(health_before.status),
      static_cast<unsigned long long>(health_before.frames),
      static_cast<unsigned long long>(health_before.samples_accepted),
      have_after ? "true" : "false", static_cast<int>(health_after.status),
      static_cast<unsigned long long>(health_after.frames),
      static_cast<unsigned long long>(health_after.samples_accepted), rejected,
      static_cast<unsigned long long>(last.frame));
  std::fclose(f);
  std::FILE* g = std::fopen((std::filesystem::path(o.out) / "last_state.txt").c_str(), "w");
  if (g == nullptr) return kExitBadInput;
  std::fprintf(g, "frame %llu\nsim_time_s %.17g\n", static_cast<unsigned long long>(last.frame),
               last.sim_time_s);
  const double* directions[3] = {last.c_tangent_m, last.c_normal_m, last.c_binormal_m};
  const std::uint16_t counts[3] = {last.n_tangent, last.n_normal, last.n_binormal};
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < counts[d]; ++k) std::fprintf(g, "c %d %d %.17g\n", d, k, directions[d][k]);
  }
  std::fprintf(g, "p_WD_m %.17g %.17g %.17g\ntension_root_N %.17g\n", last.p_WD_m.x, last.p_WD_m.y,
               last.p_WD_m.z, last.tension_root_N);
  std::fclose(g);
  std::fprintf(stderr, "cyclone_host_peer: %d of %d frames answered, %d HoseState (%d running)\n",
               answered, o.frames, states, running);
  return answered == o.frames ? kExitOk : kExitFailed;
}

}  // namespace
}  // namespace aar::interop

int main(int argc, char** argv) {
  aar::interop::Options options;
  if (!aar::interop::Parse(argc, argv, options)) return aar::interop::kExitBadInput;
  try {
    return aar::interop::Run(options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "cyclone_host_peer: %s\n", e.what());
    return aar::interop::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cyclone_host_peer: %s\n", e.what());
    return aar::interop::kExitFailed;
  }
}
