#include "tools/ig/ig_convert.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

namespace aar::tools {
namespace {

// A straight 30 m hose along -x of A, tilting down, with sine basis samples: every value a
// distinct, exactly representable function of its indices so that a copied field is found by
// EXPECT_EQ and a swapped one is not.
constexpr double kLength_m = 30.0;
constexpr std::size_t kSamples = 65;

::aar::Vector3 V(double x, double y, double z) {
  ::aar::Vector3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

::aar::Quaternion Q(double w, double x, double y, double z) {
  ::aar::Quaternion q;
  q.w(w);
  q.x(x);
  q.y(y);
  q.z(z);
  return q;
}

std::unique_ptr<::aar::HoseModel> MakeModel() {
  auto m = std::make_unique<::aar::HoseModel>();
  m->hose_id(3);
  m->revision(9);
  m->length_m(kLength_m);
  m->n_tangent(6);
  m->n_normal(12);
  m->n_binormal(40);  // more than an IG holds: cut to aar_ig::kMaxModes
  m->n_samples(static_cast<std::uint16_t>(kSamples));
  for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
    const double s = kLength_m * static_cast<double>(j) / static_cast<double>(kSamples - 1);
    m->s_m()[j] = s;
    m->p_ref_A_m()[j] = V(-s, 0.01 * s, 0.2 * s);
    m->tangent_A()[j] = V(-1.0, 0.0, 0.0);
    m->normal_A()[j] = V(0.0, 0.0, 1.0);
    m->binormal_A()[j] = V(0.0, 1.0, 0.0);
    for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
      const double x = 0.1 * static_cast<double>(k + 1) * s;
      m->basis_tangent()[k][j] = static_cast<float>(std::sin(x));
      m->basis_normal()[k][j] = static_cast<float>(std::sin(x + 1.0));
      m->basis_binormal()[k][j] = static_cast<float>(std::sin(x + 2.0));
    }
  }
  return m;
}

TEST(IgConvert, DescriptionCopiesEveryFieldAndCutsTheFunctionCountsToTheIgs) {
  const auto m = MakeModel();
  auto d = std::make_unique<aar_ig::HoseDescription>();
  ToIgDescription(*m, *d);
  EXPECT_EQ(d->revision, 9u);
  EXPECT_EQ(d->length_m, kLength_m);
  EXPECT_EQ(d->n_modes[0], 6);
  EXPECT_EQ(d->n_modes[1], 12);
  EXPECT_EQ(d->n_modes[2], aar_ig::kMaxModes);
  EXPECT_EQ(d->n_samples, static_cast<int>(kSamples));
  for (std::size_t j = 0; j < ::aar::MAX_HOSE_SAMPLES; ++j) {
    EXPECT_EQ(d->s_m[j], m->s_m()[j]);
    EXPECT_EQ(d->p_ref_A_m[j][0], m->p_ref_A_m()[j].x());
    EXPECT_EQ(d->p_ref_A_m[j][2], m->p_ref_A_m()[j].z());
    EXPECT_EQ(d->frame_A[0][j][0], -1.0);
    EXPECT_EQ(d->frame_A[1][j][2], 1.0);
    EXPECT_EQ(d->frame_A[2][j][1], 1.0);
    for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
      EXPECT_EQ(d->basis[0][k][j], m->basis_tangent()[k][j]);
      EXPECT_EQ(d->basis[1][k][j], m->basis_normal()[k][j]);
      EXPECT_EQ(d->basis[2][k][j], m->basis_binormal()[k][j]);
    }
  }
}

TEST(IgConvert, ZeroCoefficientsRebuildTheReferenceShapeAtTheExit) {
  // zero coefficients: the rebuilt hose is the reference shape moved to the exit; the shape is
  // linear in s, which the IG's cubic interpolation reproduces to rounding (k eps |p|, k = 64
  // operations on coordinates up to 3100 m)
  const auto m = MakeModel();
  auto d = std::make_unique<aar_ig::HoseDescription>();
  ToIgDescription(*m, *d);
  ::aar::HoseState state;
  state.model_revision(9);
  state.p_WH_m(V(10.0, -5.0, -3048.0));
  state.q_WA(Q(1.0, 0.0, 0.0, 0.0));
  aar_ig::HoseCoefficients c;
  ToIgCoefficients(state, c);
  EXPECT_EQ(c.model_revision, 9u);
  EXPECT_EQ(c.q_WA[0], 1.0);
  constexpr int kPoints = 11;
  double points[kPoints][3];
  ASSERT_TRUE(aar_ig::Reconstruct(*d, c, kPoints, points));
  constexpr double kRounding_m = 64.0 * 3100.0 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < kPoints; ++i) {
    const double s = kLength_m * i / (kPoints - 1);
    const double expected[3] = {10.0 - s, -5.0 + 0.01 * s, -3048.0 + 0.2 * s};
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(points[i][a], expected[a], kRounding_m) << i;
  }
}

TEST(IgConvert, CoefficientsCopyEveryDirectionAndThePose) {
  ::aar::HoseState state;
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    state.c_tangent_m()[k] = 0.5 * static_cast<double>(k);
    state.c_normal_m()[k] = -0.25 * static_cast<double>(k);
    state.c_binormal_m()[k] = 0.125 * static_cast<double>(k);
  }
  state.p_WH_m(V(1.0, 2.0, 3.0));
  state.q_WA(Q(0.5, 0.5, -0.5, 0.5));
  aar_ig::HoseCoefficients c;
  ToIgCoefficients(state, c);
  for (std::size_t k = 0; k < ::aar::MAX_MODES; ++k) {
    EXPECT_EQ(c.c_m[0][k], state.c_tangent_m()[k]);
    EXPECT_EQ(c.c_m[1][k], state.c_normal_m()[k]);
    EXPECT_EQ(c.c_m[2][k], state.c_binormal_m()[k]);
  }
  EXPECT_EQ(c.p_WH_m[1], 2.0);
  EXPECT_EQ(c.q_WA[0], 0.5);  // scalar first, like the IDL
  EXPECT_EQ(c.q_WA[2], -0.5);
}

}  // namespace
}  // namespace aar::tools
