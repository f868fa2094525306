#include "tools/ig/aar_hose_ig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"

namespace aar_ig {
namespace {

constexpr double kLength = 30.0;  // [m]

/// A description with n uniform samples, a reference shape p(s) and a constant frame, no modes.
template <class Shape>
std::unique_ptr<HoseDescription> Describe(int n, Shape shape) {
  auto d = std::make_unique<HoseDescription>();
  d->length_m = kLength;
  d->n_samples = n;
  for (int j = 0; j < n; ++j) {
    const double s = kLength * j / (n - 1);
    d->s_m[j] = s;
    const auto p = shape(s);
    for (int a = 0; a < 3; ++a) d->p_ref_A_m[j][a] = p[a];
    for (int dir = 0; dir < 3; ++dir) {
      for (int a = 0; a < 3; ++a) d->frame_A[dir][j][a] = dir == a ? 1.0 : 0.0;
    }
  }
  return d;
}

struct Vec {
  double v[3];
  double operator[](int i) const { return v[i]; }
};

TEST(AarHoseIg, ReproducesAQuadraticShapeExactlyEverywhere) {
  auto quadratic = [](double s) { return Vec{{-s, 0.1 * s, 0.004 * s * s}}; };
  const auto d = Describe(17, quadratic);
  HoseCoefficients c;
  constexpr double kRoundOff = 1e-12;  // [m], a few ulps of 30 m
  for (double s = 0.0; s <= kLength; s += 0.37) {
    double p[3];
    PointA(*d, c, s, p);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], quadratic(s)[a], kRoundOff) << s;
  }
}

double MaxErrorOfSine(int n) {
  auto wave = [](double s) { return Vec{{0.0, 0.0, std::sin(0.7 * s)}}; };
  const auto d = Describe(n, wave);
  HoseCoefficients c;
  double worst = 0.0;
  for (double s = 0.0; s <= kLength; s += 0.01) {
    double p[3];
    PointA(*d, c, s, p);
    worst = std::max(worst, std::abs(p[2] - wave(s)[2]));
  }
  return worst;
}

TEST(AarHoseIg, InterpolationErrorFallsAsTheCubeOfTheSpacing) {
  // O(h^3): halving h divides the error by 8; allow the order 2.7 for the pre-asymptotic range
  constexpr double kMinOrder = 2.7;
  const double coarse = MaxErrorOfSine(33);
  const double fine = MaxErrorOfSine(65);
  EXPECT_GT(std::log2(coarse / fine), kMinOrder) << coarse << " " << fine;
}

TEST(AarHoseIg, AddsModesAlongTheirFrameVectorsAndPlacesTheHoseInW) {
  auto straight = [](double s) { return Vec{{-s, 0.0, 0.0}}; };
  auto d = Describe(31, straight);
  d->revision = 4;
  d->n_modes[1] = 1;  // one normal-direction function, B(s) = s / L
  for (int j = 0; j < d->n_samples; ++j) {
    d->basis[1][0][j] = static_cast<float>(d->s_m[j] / kLength);
    // normal direction of the frame points down (A z)
    d->frame_A[1][j][0] = 0.0;
    d->frame_A[1][j][1] = 0.0;
    d->frame_A[1][j][2] = 1.0;
  }
  HoseCoefficients c;
  c.model_revision = 4;
  c.c_m[1][0] = 2.0;  // 2 m of droop at the end
  c.p_WH_m[0] = 100.0;
  c.p_WH_m[2] = -3000.0;
  // A -> W: 90 deg about z (heading east): A x -> W y
  c.q_WA[0] = std::sqrt(0.5);
  c.q_WA[3] = std::sqrt(0.5);
  double out[5][3];
  ASSERT_TRUE(Reconstruct(*d, c, 5, out));
  constexpr double kFloatTol = 1e-6;  // [m], the basis is sampled in float (2^-24 relative)
  // end point: p_A = (-30, 0, 2) -> W = (100 + 0, -30, -3000 + 2)
  EXPECT_NEAR(out[4][0], 100.0, kFloatTol);
  EXPECT_NEAR(out[4][1], -30.0, kFloatTol);
  EXPECT_NEAR(out[4][2], -2998.0, kFloatTol);
  // midpoint: p_A = (-15, 0, 1)
  EXPECT_NEAR(out[2][1], -15.0, kFloatTol);
  EXPECT_NEAR(out[2][2], -2999.0, kFloatTol);
}

TEST(AarHoseIg, RefusesAStateOfAnotherRevisionOrABadDescription) {
  auto straight = [](double s) { return Vec{{-s, 0.0, 0.0}}; };
  auto d = Describe(9, straight);
  d->revision = 2;
  HoseCoefficients c;
  c.model_revision = 1;
  double out[2][3] = {{7, 7, 7}, {7, 7, 7}};
  EXPECT_FALSE(Reconstruct(*d, c, 2, out));
  EXPECT_EQ(out[0][0], 7.0);
  c.model_revision = 2;
  d->n_modes[0] = kMaxModes + 1;
  EXPECT_FALSE(Reconstruct(*d, c, 2, out));
  d->n_modes[0] = 0;
  d->n_samples = 2;
  EXPECT_FALSE(Reconstruct(*d, c, 2, out));
}

/// The header's description of the simulator's own (what a HoseModel carries).
std::unique_ptr<HoseDescription> FromSimulator(const aar::HoseDescriptionData& in) {
  auto d = std::make_unique<HoseDescription>();
  d->revision = in.revision;
  d->length_m = in.length_m;
  d->n_samples = in.n_samples;
  for (int dir = 0; dir < 3; ++dir) d->n_modes[dir] = in.n_modes[static_cast<std::size_t>(dir)];
  for (std::size_t j = 0; j < static_cast<std::size_t>(in.n_samples); ++j) {
    d->s_m[j] = in.s_m[j];
    for (int a = 0; a < 3; ++a) {
      d->p_ref_A_m[j][a] = in.p_ref_A[j][a];
      for (std::size_t dir = 0; dir < 3; ++dir) d->frame_A[dir][j][a] = in.frame_A[dir][j][a];
    }
    for (std::size_t dir = 0; dir < 3; ++dir) {
      for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxModes); ++k) {
        d->basis[dir][k][j] = in.basis[dir][k][j];
      }
    }
  }
  return d;
}

/// The same sum with every sampled quantity interpolated linearly in s (for comparison).
void LinearPointA(const HoseDescription& d, const HoseCoefficients& c, double s, double out[3]) {
  const double h = (d.s_m[d.n_samples - 1] - d.s_m[0]) / (d.n_samples - 1);
  const int j = std::min(static_cast<int>((s - d.s_m[0]) / h), d.n_samples - 2);
  const double f = (s - d.s_m[j]) / h;
  for (int a = 0; a < 3; ++a) out[a] = 0.0;
  for (int i = 0; i < 2; ++i) {
    const int jj = j + i;
    const double w = i == 0 ? 1.0 - f : f;
    double p[3] = {d.p_ref_A_m[jj][0], d.p_ref_A_m[jj][1], d.p_ref_A_m[jj][2]};
    for (int dir = 0; dir < 3; ++dir) {
      double amplitude = 0.0;
      for (int k = 0; k < d.n_modes[dir]; ++k) amplitude += c.c_m[dir][k] * d.basis[dir][k][jj];
      for (int a = 0; a < 3; ++a) p[a] += amplitude * d.frame_A[dir][jj][a];
    }
    for (int a = 0; a < 3; ++a) out[a] += w * p[a];
  }
}

TEST(AarHoseIg, RebuildsTheSimulatorsContinuousHoseToTheAccuracyTheContractStates) {
  // the approach scenario (a receiver closing in with its bow wave, the basket displaced): the
  // hose rebuilt from the description's samples and the coefficients, at the midpoints between
  // samples (where interpolation errs most), against the simulator's own continuous shape
  const std::string source = AAR_SOURCE_DIR;
  const aar::Scenario scenario = aar::LoadScenario(source + "/config/scenarios/approach.yaml");
  const aar::Config config =
      aar::LoadConfigForScenario(source + "/config/c130_gripen.yaml", scenario, {});
  aar::ModalSimulator sim(HoseSimParamsFromConfig(config));
  const auto d = FromSimulator(sim.description());
  ASSERT_EQ(d->n_samples, kMaxSamples);
  const int count = 2 * (d->n_samples - 1) + 1;  // every sample and every midpoint
  std::vector<aar::Vec3> exact(static_cast<std::size_t>(count));
  constexpr double kSecondsBetweenChecks = 1.0;
  constexpr double kScenarioSeconds = 20.0;
  const double dt = sim.dt();
  const auto steps_between = static_cast<int>(std::lround(kSecondsBetweenChecks / dt));
  double cubic_error = 0.0;   // across the curve [m]
  double linear_error = 0.0;  // across the curve [m]
  double slide = 0.0;         // along the curve [m]
  for (int k = 0; k * dt < kScenarioSeconds; ++k) {
    ASSERT_EQ(sim.Step(aar::ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * dt)),
              aar::SimStatus::kOk);
    if ((k + 1) % steps_between != 0) continue;
    const aar::SimOutputs& o = sim.outputs();
    HoseCoefficients c;
    c.model_revision = o.model_revision;
    for (std::size_t dir = 0; dir < 3; ++dir) {
      for (std::size_t m = 0; m < static_cast<std::size_t>(kMaxModes); ++m) {
        c.c_m[dir][m] = o.coefficients[dir].c[m];
      }
    }
    sim.ShapeA(count, exact.data());
    for (int i = 1; i < count; i += 2) {
      const double s = d->length_m * i / (count - 1);
      double cubic[3];
      double linear[3];
      PointA(*d, c, s, cubic);
      LinearPointA(*d, c, s, linear);
      const aar::Vec3& e = exact[static_cast<std::size_t>(i)];
      // the local tangent of the exact curve (central difference over the neighbouring samples)
      const aar::Vec3 t =
          (exact[static_cast<std::size_t>(i + 1)] - exact[static_cast<std::size_t>(i - 1)])
              .normalized();
      const aar::Vec3 cubic_error_A = aar::Vec3(cubic[0], cubic[1], cubic[2]) - e;
      const aar::Vec3 linear_error_A = aar::Vec3(linear[0], linear[1], linear[2]) - e;
      cubic_error = std::max(cubic_error, (cubic_error_A - cubic_error_A.dot(t) * t).norm());
      linear_error = std::max(linear_error, (linear_error_A - linear_error_A.dot(t) * t).norm());
      slide = std::max(slide, std::abs(cubic_error_A.dot(t)));
    }
  }
  // idl/aar.idl (HoseModel) states these bounds for the default hose. Across the curve (what a
  // picture shows): the cubic's O(h^3) error at h = L/128 = 0.23 m and the float rounding of
  // the basis, 6e-8 of each term, with a factor 2 for other flight conditions. Along it: the
  // tangent coefficients carry the fit of the companions' tangential motion by the axial
  // functions (exact at the basket), whose residual slides points along the drawn curve by a
  // few 1e-5 m (measured 2.0e-5 m), bounded with a factor 2.5
  constexpr double kStatedCubicAccuracy_m = 2e-6;
  constexpr double kStatedSlide_m = 5e-5;
  std::printf("[measured] across the curve: cubic %.2e m, linear %.2e m; along it %.2e m\n",
              cubic_error, linear_error, slide);
  EXPECT_LT(cubic_error, kStatedCubicAccuracy_m);
  EXPECT_LT(cubic_error, linear_error);
  EXPECT_LT(slide, kStatedSlide_m);
  RecordProperty("catmull_rom_max_error_m", std::to_string(cubic_error));
  RecordProperty("linear_max_error_m", std::to_string(linear_error));
  RecordProperty("along_curve_max_m", std::to_string(slide));
}

}  // namespace
}  // namespace aar_ig
