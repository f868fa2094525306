/// \file
/// An image generator's subscriber written against Eclipse Cyclone DDS 0.10 only (its C API and
/// its own idlc types of idl/aar.idl) and tools/ig/aar_hose_ig.h: joins a running aar_node late,
/// takes the HoseModel (reliable, transient local) and every HoseState (best effort), and rebuilds
/// the hose at --points points per HoseState. Writes into --out: hose_points.csv (frame, index,
/// x_m, y_m, z_m in W, %.17g) and summary.json (when the HoseModel reader was matched and when
/// the model arrived, both CLOCK_MONOTONIC [ns], and the counts). Runs for --duration seconds.
/// Exit codes: 0 ok, 1 no HoseModel or a DDS error, 2 bad input.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tests/interop/cyclone_peer.hpp"
#include "tools/ig/aar_hose_ig.h"

namespace aar::interop {
namespace {

constexpr auto kPoll = std::chrono::microseconds(500);

struct Options {
  std::string config;
  std::string out;
  int domain = -1;
  int points = 0;
  double duration_s = 0.0;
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
    } else if (key == "--points") {
      o.points = std::atoi(value);
    } else if (key == "--duration") {
      o.duration_s = std::atof(value);
    } else {
      std::fprintf(stderr, "cyclone_ig_peer: unknown option %s\n", key.c_str());
      return false;
    }
  }
  if (o.config.empty() || o.out.empty() || o.domain < 0 || o.domain > 232 || o.points < 2 ||
      !(o.duration_s > 0.0)) {
    std::fprintf(stderr,
                 "usage: cyclone_ig_peer --config FILE --out DIR --domain ID --points N (>= 2) "
                 "--duration S\n");
    return false;
  }
  return true;
}

/// The header's description of a HoseModel.
void ToDescription(const aar_HoseModel& m, aar_ig::HoseDescription& d) {
  d.revision = m.revision;
  d.length_m = m.length_m;
  d.n_modes[0] = std::min<int>(m.n_tangent, aar_ig::kMaxModes);
  d.n_modes[1] = std::min<int>(m.n_normal, aar_ig::kMaxModes);
  d.n_modes[2] = std::min<int>(m.n_binormal, aar_ig::kMaxModes);
  d.n_samples = std::min<int>(m.n_samples, aar_ig::kMaxSamples);
  for (int j = 0; j < aar_ig::kMaxSamples; ++j) {
    d.s_m[j] = m.s_m[j];
    const aar_Vector3* v[4] = {&m.p_ref_A_m[j], &m.tangent_A[j], &m.normal_A[j], &m.binormal_A[j]};
    const double xyz[4][3] = {{v[0]->x, v[0]->y, v[0]->z},
                              {v[1]->x, v[1]->y, v[1]->z},
                              {v[2]->x, v[2]->y, v[2]->z},
                              {v[3]->x, v[3]->y, v[3]->z}};
    for (int a = 0; a < 3; ++a) {
      d.p_ref_A_m[j][a] = xyz[0][a];
      for (int dir = 0; dir < 3; ++dir) d.frame_A[dir][j][a] = xyz[dir + 1][a];
    }
    for (int k = 0; k < aar_ig::kMaxModes; ++k) {
      d.basis[0][k][j] = m.basis_tangent[k][j];
      d.basis[1][k][j] = m.basis_normal[k][j];
      d.basis[2][k][j] = m.basis_binormal[k][j];
    }
  }
}

/// The header's coefficients of a HoseState.
void ToCoefficients(const aar_HoseState& s, aar_ig::HoseCoefficients& c) {
  c.model_revision = s.model_revision;
  for (int k = 0; k < aar_ig::kMaxModes; ++k) {
    c.c_m[0][k] = s.c_tangent_m[k];
    c.c_m[1][k] = s.c_normal_m[k];
    c.c_m[2][k] = s.c_binormal_m[k];
  }
  c.p_WH_m[0] = s.p_WH_m.x;
  c.p_WH_m[1] = s.p_WH_m.y;
  c.p_WH_m[2] = s.p_WH_m.z;
  c.q_WA[0] = s.q_WA.w;
  c.q_WA[1] = s.q_WA.x;
  c.q_WA[2] = s.q_WA.y;
  c.q_WA[3] = s.q_WA.z;
}

int Run(const Options& o) {
  std::filesystem::create_directories(o.out);
  std::FILE* points_file =
      std::fopen((std::filesystem::path(o.out) / "hose_points.csv").c_str(), "w");
  if (points_file == nullptr) throw std::invalid_argument(o.out + ": cannot write there");
  std::fprintf(points_file, "frame,sim_time_s,index,x_m,y_m,z_m\n");

  CycloneParticipant p(o.config, o.domain);
  dds_qos_t* model_qos = ReliableQos(1, true);
  dds_qos_t* state_qos = BestEffortQos();
  const dds_entity_t model_reader = Check(
      dds_create_reader(p.get(), p.Topic(&aar_HoseModel_desc, kTopicHoseModel), model_qos, nullptr),
      "HoseModel reader");
  const dds_entity_t state_reader = Check(
      dds_create_reader(p.get(), p.Topic(&aar_HoseState_desc, kTopicHoseState), state_qos, nullptr),
      "HoseState reader");
  dds_delete_qos(model_qos);
  dds_delete_qos(state_qos);

  auto model = std::make_unique<aar_HoseModel>();
  auto description = std::make_unique<aar_ig::HoseDescription>();
  aar_HoseState state{};
  std::vector<double> buffer(static_cast<std::size_t>(o.points) * 3);
  auto* out = reinterpret_cast<double(*)[3]>(buffer.data());
  std::int64_t matched_ns = -1;
  std::int64_t model_ns = -1;
  int models = 0;
  int states = 0;
  int rebuilt = 0;
  const std::int64_t end_ns = MonotonicNs() + static_cast<std::int64_t>(o.duration_s * 1e9);
  while (MonotonicNs() < end_ns) {
    if (matched_ns < 0) {
      dds_subscription_matched_status_t st{};
      dds_get_subscription_matched_status(model_reader, &st);
      if (st.current_count > 0) matched_ns = MonotonicNs();
    }
    void* model_samples[1] = {model.get()};
    dds_sample_info_t info[1];
    while (dds_take(model_reader, model_samples, info, 1, 1) > 0) {
      if (!info[0].valid_data) continue;
      if (model_ns < 0) model_ns = MonotonicNs();
      ToDescription(*model, *description);
      ++models;
    }
    void* state_samples[1] = {&state};
    while (dds_take(state_reader, state_samples, info, 1, 1) > 0) {
      if (!info[0].valid_data) continue;
      ++states;
      if (models == 0) continue;
      aar_ig::HoseCoefficients c;
      ToCoefficients(state, c);
      if (!aar_ig::Reconstruct(*description, c, o.points, out)) continue;
      ++rebuilt;
      for (int i = 0; i < o.points; ++i) {
        std::fprintf(points_file, "%llu,%.17g,%d,%.17g,%.17g,%.17g\n",
                     static_cast<unsigned long long>(state.frame), state.sim_time_s, i, out[i][0],
                     out[i][1], out[i][2]);
      }
    }
    std::this_thread::sleep_for(kPoll);
  }
  std::fclose(points_file);

  std::FILE* f = std::fopen((std::filesystem::path(o.out) / "summary.json").c_str(), "w");
  if (f == nullptr) throw std::invalid_argument(o.out + ": cannot write summary.json");
  std::fprintf(f,
               "{\"matched_ns\": %lld, \"model_ns\": %lld, \"models\": %d, \"states\": %d, "
               "\"rebuilt\": %d}\n",
               static_cast<long long>(matched_ns), static_cast<long long>(model_ns), models, states,
               rebuilt);
  std::fclose(f);
  std::fprintf(stderr, "cyclone_ig_peer: %d HoseModel, %d HoseState, %d hoses rebuilt\n", models,
               states, rebuilt);
  return models > 0 ? kExitOk : kExitFailed;
}

}  // namespace
}  // namespace aar::interop

int main(int argc, char** argv) {
  aar::interop::Options options;
  if (!aar::interop::Parse(argc, argv, options)) return aar::interop::kExitBadInput;
  try {
    return aar::interop::Run(options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "cyclone_ig_peer: %s\n", e.what());
    return aar::interop::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cyclone_ig_peer: %s\n", e.what());
    return aar::interop::kExitFailed;
  }
}
