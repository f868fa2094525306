#include "tools/ig/ig_convert.hpp"

#include <algorithm>
#include <cstddef>

namespace aar::tools {

void ToIgDescription(const ::aar::HoseModel& in, aar_ig::HoseDescription& out) noexcept {
  out.revision = in.revision();
  out.length_m = in.length_m();
  out.n_modes[0] = std::min<int>(in.n_tangent(), aar_ig::kMaxModes);
  out.n_modes[1] = std::min<int>(in.n_normal(), aar_ig::kMaxModes);
  out.n_modes[2] = std::min<int>(in.n_binormal(), aar_ig::kMaxModes);
  out.n_samples = std::min<int>(in.n_samples(), aar_ig::kMaxSamples);
  for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
    out.s_m[j] = in.s_m()[j];
    const ::aar::Vector3* frames[3] = {&in.tangent_A()[j], &in.normal_A()[j], &in.binormal_A()[j]};
    out.p_ref_A_m[j][0] = in.p_ref_A_m()[j].x();
    out.p_ref_A_m[j][1] = in.p_ref_A_m()[j].y();
    out.p_ref_A_m[j][2] = in.p_ref_A_m()[j].z();
    for (std::size_t d = 0; d < 3; ++d) {
      out.frame_A[d][j][0] = frames[d]->x();
      out.frame_A[d][j][1] = frames[d]->y();
      out.frame_A[d][j][2] = frames[d]->z();
    }
  }
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
      out.basis[0][k][j] = in.basis_tangent()[k][j];
      out.basis[1][k][j] = in.basis_normal()[k][j];
      out.basis[2][k][j] = in.basis_binormal()[k][j];
    }
  }
}

void ToIgCoefficients(const ::aar::HoseState& in, aar_ig::HoseCoefficients& out) noexcept {
  out.model_revision = in.model_revision();
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    out.c_m[0][k] = in.c_tangent_m()[k];
    out.c_m[1][k] = in.c_normal_m()[k];
    out.c_m[2][k] = in.c_binormal_m()[k];
  }
  out.p_WH_m[0] = in.p_WH_m().x();
  out.p_WH_m[1] = in.p_WH_m().y();
  out.p_WH_m[2] = in.p_WH_m().z();
  out.q_WA[0] = in.q_WA().w();
  out.q_WA[1] = in.q_WA().x();
  out.q_WA[2] = in.q_WA().y();
  out.q_WA[3] = in.q_WA().z();
}

}  // namespace aar::tools
