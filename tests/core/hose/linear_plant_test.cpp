#include "core/hose/linear_plant.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "tests/support/test_length.hpp"

namespace aar {
namespace {

using Complex = std::complex<double>;

/// Lumped segments of the reference's linearisation: its sixth transverse frequencies change by
/// about 1e-3 from N = 40 to 80 (second order in l_0), well inside the 1 % being checked.
constexpr int kSegments = 80;

/// The hose of a new user's first try: 22.86 m, 4.11 kg/m, EI ~ 0, a 29.5 kg basket without lift,
/// 3000 m, 105 m/s, every flow field off. The reference without internal (Kelvin-Voigt) damping,
/// which the modal model does not have: at EA = 1e5 N it adds 25 % to the damping of the first
/// axial mode.
std::string IllustrativeHose(double axial_stiffness, int segments) {
  return "flight: {altitude_m: 3000.0, true_airspeed_mps: 105.0}\n"
         "hose: {length_m: 22.86, outer_diameter_m: 0.067, inner_diameter_m: 0.05,"
         " linear_density_kg_per_m: 4.11, bending_stiffness_N_m2: 0.0, axial_stiffness_N: " +
         std::to_string(axial_stiffness) +
         "}\n"
         "drogue: {mass_kg: 29.5, radius_m: 0.305, drag_coefficient: 0.556,"
         " lift_curve_slope_per_rad: 0.0}\n"
         "flow: {tanker_wake: {enabled: false}, slipstream: {enabled: false}}\n"
         "reference: {internal_damping_s: 0.0, segments: " +
         std::to_string(segments) + "}\n";
}

/// The configuration's default hose and basket (30 m, EI 30 N m^2, the basket with its lift and
/// moment slopes, 110 m/s) with the flow fields off, so that its steady shape is planar.
std::string DefaultHose(double axial_stiffness, int segments) {
  return "hose: {axial_stiffness_N: " + std::to_string(axial_stiffness) +
         "}\n"
         "flow: {tanker_wake: {enabled: false}, slipstream: {enabled: false}}\n"
         "reference: {internal_damping_s: 0.0, segments: " +
         std::to_string(segments) + "}\n";
}

/// Both plants of one configuration.
struct Plants {
  LinearPlant modal;
  LinearPlant reference;
};

Plants MakePlants(const Config& config, RelativeWind wind = RelativeWind::kHoseAndBasket) {
  const HoseSimParams params = HoseSimParamsFromConfig(config);
  const ModalSimulator modal(params);
  const ReferenceSimulator ref(params);
  return {ModalPlant(modal.model(), wind),
          ReferencePlant(ref.model(), ref.equilibrium(), ref.SteadyLoads(), wind)};
}

/// The modes of one plane, lowest first.
std::vector<PlantMode> Plane(const std::vector<PlantMode>& modes, bool lateral) {
  std::vector<PlantMode> out;
  for (const PlantMode& m : modes) {
    if (m.lateral == lateral) out.push_back(m);
  }
  return out;
}

TEST(ModalPlant, ItsStateMatrixIsTheModelsFirstOrderMatrix) {
  // the accelerations AccelerationsAndRootTension gives are those of the linear model: their
  // central differences (h = 1e-6 m, 1e-4 m/s; truncation h^2 |Q'''| and rounding eps |Q| / h,
  // both below 1e-6 of the largest entry) equal -M^-1 K and -M^-1 C
  constexpr double kJacobianRelTol = 1e-6;
  const Config config = LoadConfigFromString(IllustrativeHose(1e7, kSegments), "fixture.yaml");
  const ModalSimulator sim(HoseSimParamsFromConfig(config));
  const ModalModel& model = sim.model();
  const LinearPlant plant = ModalPlant(model);
  const int n = model.size();
  ModalShape shape;
  std::vector<double> x(static_cast<std::size_t>(2 * n), 0.0), plus(x.size()), minus(x.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, 2 * static_cast<Eigen::Index>(n));
  for (int j = 0; j < 2 * n; ++j) {
    const double h = j < n ? model.params().fd_step_position : model.params().fd_step_velocity;
    const auto jj = static_cast<std::size_t>(j);
    x[jj] = h;
    model.AccelerationsAndRootTension(x.data(), x.data() + n, model.steady_air(), shape,
                                      plus.data());
    x[jj] = -h;
    model.AccelerationsAndRootTension(x.data(), x.data() + n, model.steady_air(), shape,
                                      minus.data());
    x[jj] = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      a(i, j) = (plus[ii] - minus[ii]) / (2.0 * h);
    }
  }
  const Eigen::MatrixXd expected = plant.A.bottomRows(n);
  EXPECT_LT((a - expected).cwiseAbs().maxCoeff(), kJacobianRelTol * expected.cwiseAbs().maxCoeff());
}

struct StiffnessCase {
  const char* hose;        ///< "illustrative" or "default"
  double axial_stiffness;  ///< EA [N]
};

/// GoogleTest's name of a case's parameter (not its bytes: CTest's test names stay the same
/// from build to build).
void PrintTo(const StiffnessCase& c, std::ostream* os) {
  *os << c.hose << " EA " << c.axial_stiffness << " N";
}

class ModalAgainstReferenceModes : public ::testing::TestWithParam<StiffnessCase> {};

TEST_P(ModalAgainstReferenceModes, SixLowestInEachPlaneMatchTheReferenceLinearisation) {
  // the requirement: frequencies within 1 %, damping ratios within 5 %, at the default function
  // counts (6 axial, 12 + 12 lateral), against the reference at N = 80, whose own error at the
  // sixth mode is ~1e-3 (second order in l_0); measured worst 0.33 % and 2.0 % (the first axial
  // mode of EA = 1e5 N), docs/validation.md §6
  constexpr double kFrequencyRelTol = 0.01;
  constexpr double kDampingRelTol = 0.05;
  constexpr std::size_t kModesPerPlane = 6;
  const StiffnessCase& c = GetParam();
  const std::string yaml = std::string(c.hose) == "illustrative"
                               ? IllustrativeHose(c.axial_stiffness, kSegments)
                               : DefaultHose(c.axial_stiffness, kSegments);
  const Config config = LoadConfigFromString(yaml, "fixture.yaml");
  const Plants plants = MakePlants(config);
  const std::vector<PlantMode> modal = Modes(plants.modal);
  const std::vector<PlantMode> reference = Modes(plants.reference);
  for (const bool lateral : {false, true}) {
    const std::vector<PlantMode> a = Plane(modal, lateral);
    const std::vector<PlantMode> b = Plane(reference, lateral);
    ASSERT_GE(a.size(), kModesPerPlane);
    ASSERT_GE(b.size(), kModesPerPlane);
    double worst_f = 0.0, worst_z = 0.0;
    for (std::size_t i = 0; i < kModesPerPlane; ++i) {
      const double df = a[i].frequency_hz / b[i].frequency_hz - 1.0;
      const double dz = a[i].damping_ratio / b[i].damping_ratio - 1.0;
      worst_f = std::max(worst_f, std::abs(df));
      worst_z = std::max(worst_z, std::abs(dz));
      EXPECT_LT(std::abs(df), kFrequencyRelTol) << (lateral ? "lateral " : "in-plane ") << i + 1;
      EXPECT_LT(std::abs(dz), kDampingRelTol) << (lateral ? "lateral " : "in-plane ") << i + 1;
    }
    std::printf(
        "[measured] %s EA %.0e %s: first %.5f / %.5f Hz, worst frequency %.3f %%, "
        "damping %.2f %%\n",
        c.hose, c.axial_stiffness, lateral ? "lateral" : "in-plane", a[0].frequency_hz,
        b[0].frequency_hz, 100.0 * worst_f, 100.0 * worst_z);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AxialStiffness, ModalAgainstReferenceModes,
    ::testing::Values(StiffnessCase{"illustrative", 1e5}, StiffnessCase{"illustrative", 1e6},
                      StiffnessCase{"illustrative", 1e7}, StiffnessCase{"illustrative", 1e8},
                      StiffnessCase{"illustrative", 1e10}, StiffnessCase{"illustrative", 1e11},
                      StiffnessCase{"default", 1e5}, StiffnessCase{"default", 1e6},
                      StiffnessCase{"default", 1e7}, StiffnessCase{"default", 1e8},
                      StiffnessCase{"default", 1e10}, StiffnessCase{"default", 1e11}),
    [](const auto& param_info) {
      return std::string(param_info.param.hose) + "_EA_1e" +
             std::to_string(
                 static_cast<int>(std::lround(std::log10(param_info.param.axial_stiffness))));
    });

TEST(ModalAgainstReferenceModes, WithoutTheCompanionsTheInPlaneModesLock) {
  // the bare functions of seed (6) at EA = 1e10 N: the first in-plane mode rises by tens of per
  // cent above the reference's (0.4254 against 0.3114 Hz), the lateral one does not (a planar
  // shape has no binormal curvature): the check above can fail
  constexpr double kLockedRise = 0.2;
  constexpr double kFrequencyRelTol = 0.01;
  const Config config = LoadConfigFromString(IllustrativeHose(1e10, kSegments), "fixture.yaml");
  const ModalSimulator sim(HoseSimParamsFromConfig(config));
  ModalModelParams params = sim.model().params();
  params.inextensional_companions = false;
  const ModalModel bare(params, sim.model().steady());
  const ReferenceSimulator ref(HoseSimParamsFromConfig(config));
  const std::vector<PlantMode> locked = Modes(ModalPlant(bare));
  const std::vector<PlantMode> reference =
      Modes(ReferencePlant(ref.model(), ref.equilibrium(), ref.SteadyLoads()));
  const double in_plane =
      Plane(locked, false)[0].frequency_hz / Plane(reference, false)[0].frequency_hz;
  const double lateral =
      Plane(locked, true)[0].frequency_hz / Plane(reference, true)[0].frequency_hz;
  std::printf("[measured] bare functions at EA 1e10: first in-plane %.4f Hz (reference %.4f)\n",
              Plane(locked, false)[0].frequency_hz, Plane(reference, false)[0].frequency_hz);
  EXPECT_GT(in_plane - 1.0, kLockedRise);
  EXPECT_LT(std::abs(lateral - 1.0), kFrequencyRelTol);
}

/// Largest amplitude-ratio error [-] and phase error [deg] of the modal transfer functions
/// against the reference's over `count` log-spaced frequencies in [f_lo, f_hi]: basket trail
/// and drop and root tension per metre of heave, basket lateral per metre of sway.
struct BandError {
  double amplitude = 0.0;
  double phase_deg = 0.0;
};

BandError CompareBand(const LinearPlant& modal, const std::vector<const LinearPlant*>& reference,
                      double f_lo, double f_hi, int count) {
  BandError e;
  for (int i = 0; i < count; ++i) {
    const double f = f_lo * std::pow(f_hi / f_lo, static_cast<double>(i) / (count - 1));
    const double omega = 2.0 * M_PI * f;
    const auto gm = FrequencyResponse(modal, omega);
    // one reference, or two (N and 3N/2) extrapolated to zero segment length (observed order 2)
    auto gr = FrequencyResponse(*reference[0], omega);
    if (reference.size() == 2) {
      const auto fine = FrequencyResponse(*reference[1], omega);
      constexpr double kRichardson = 1.0 / (1.5 * 1.5 - 1.0);  // (N/N')^2 / (1 - (N/N')^2)
      gr = fine + kRichardson * (fine - gr);
    }
    const std::array<std::pair<int, int>, 4> entries = {
        {{0, 1}, {2, 1}, {kPlantTension, 1}, {1, 0}}};
    for (const auto& [row, col] : entries) {
      const Complex ratio = gm(row, col) / gr(row, col);
      e.amplitude = std::max(e.amplitude, std::abs(std::abs(ratio) - 1.0));
      e.phase_deg = std::max(e.phase_deg, std::abs(std::arg(ratio)) * 180.0 / M_PI);
    }
  }
  return e;
}

/// The requirement on the transfer functions: 3 % in amplitude and 3 deg in phase.
constexpr double kTransferAmplitudeTol = 0.03;
constexpr double kTransferPhaseTolDeg = 3.0;

TEST(ModalAgainstReferenceTransfer, DefaultCountsMatchTheReferenceToOneHertz) {
  // default function counts against the reference at N = 80, 0.05-1 Hz (measured worst 1.8 %,
  // 1.0 deg for the default hose, 0.7 %, 0.4 deg for the illustrative one). Above 1 Hz both
  // models' discretisations err by several per cent (docs/validation.md §6; the test below)
  constexpr int kFrequencies = 41;
  for (const std::string& yaml : {IllustrativeHose(1e7, kSegments), DefaultHose(1e6, kSegments)}) {
    const Config config = LoadConfigFromString(yaml, "fixture.yaml");
    const Plants plants = MakePlants(config);
    const BandError e = CompareBand(plants.modal, {&plants.reference}, 0.05, 1.0, kFrequencies);
    std::printf("[measured] %.1f m hose, 0.05-1 Hz: amplitude %.2f %%, phase %.2f deg\n",
                config.hose.length_m, 100.0 * e.amplitude, e.phase_deg);
    EXPECT_LT(e.amplitude, kTransferAmplitudeTol);
    EXPECT_LT(e.phase_deg, kTransferPhaseTolDeg);
  }
}

TEST(ModalAgainstReferenceTransfer,
     TwentyFourLateralFunctionsMatchTheConvergedReferenceToTwoHertz) {
  // 0.05-2 Hz: the reference extrapolated from N = 160 and 240 (its O(l_0^2) error removed; the
  // N = 80 reference is 17 % off at 1.7 Hz in sway), the modal model with 24 lateral functions
  // (measured worst 1.1 %, 0.5 deg; with the default 12 it is 18 %, 10 deg at 2 Hz). Reduced
  // (sanitizers): 11 frequencies, every fourth of the 41, both ends among them
  const int frequencies = test::FullOrReduced(41, 11);
  for (const bool illustrative : {true, false}) {
    std::vector<std::unique_ptr<LinearPlant>> references;
    for (const int segments : {160, 240}) {
      const Config config = LoadConfigFromString(
          illustrative ? IllustrativeHose(1e7, segments) : DefaultHose(1e6, segments),
          "fixture.yaml");
      const ReferenceSimulator ref(HoseSimParamsFromConfig(config));
      references.push_back(std::make_unique<LinearPlant>(
          ReferencePlant(ref.model(), ref.equilibrium(), ref.SteadyLoads())));
    }
    Config config = LoadConfigFromString(
        illustrative ? IllustrativeHose(1e7, kSegments) : DefaultHose(1e6, kSegments),
        "fixture.yaml");
    config.hose.lateral_modes = 24;
    const ModalSimulator modal(HoseSimParamsFromConfig(config));
    const BandError e =
        CompareBand(ModalPlant(modal.model()), {references[0].get(), references[1].get()}, 0.05,
                    2.0, frequencies);
    std::printf(
        "[measured] %s hose, 24 lateral functions, 0.05-2 Hz: amplitude %.2f %%, "
        "phase %.2f deg\n",
        illustrative ? "illustrative" : "default", 100.0 * e.amplitude, e.phase_deg);
    EXPECT_LT(e.amplitude, kTransferAmplitudeTol);
    EXPECT_LT(e.phase_deg, kTransferPhaseTolDeg);
  }
}

TEST(ModalAgainstReferenceTransfer, RootTensionConvergesInTheAxialFunctions) {
  // the force-balance root tension per metre of exit heave at 0.1 and 0.3 Hz (EA = 1e7 N) is the
  // reference's (402.7 N/m at 0.3 Hz) with 3 axial functions already; EA times the strain of the
  // bare axial series gave 2074, 1376 and 901 N/m at 6, 12 and 24 functions. Bound: 0.5 % (the
  // reference at N = 80 is within 0.01 % of N = 160 here; measured modal 0.005 %)
  constexpr double kTensionRelTol = 5e-3;
  const Config base = LoadConfigFromString(IllustrativeHose(1e7, kSegments), "fixture.yaml");
  const ReferenceSimulator ref(HoseSimParamsFromConfig(base));
  const LinearPlant reference = ReferencePlant(ref.model(), ref.equilibrium(), ref.SteadyLoads());
  for (const double f : {0.1, 0.3}) {
    const double omega = 2.0 * M_PI * f;
    const Complex expected = FrequencyResponse(reference, omega)(kPlantTension, 1);
    for (const int axial : {3, 6, 12, 24}) {
      Config config = base;
      config.hose.axial_modes = axial;
      const ModalSimulator modal(HoseSimParamsFromConfig(config));
      const Complex got = FrequencyResponse(ModalPlant(modal.model()), omega)(kPlantTension, 1);
      std::printf("[measured] %.1f Hz, %2d axial functions: %.2f N/m (reference %.2f)\n", f, axial,
                  std::abs(got), std::abs(expected));
      EXPECT_LT(std::abs(got / expected - 1.0), kTensionRelTol) << f << " Hz, " << axial;
    }
  }
}

TEST(ModalAgainstReferenceTransfer, ThePhaseAtTheFirstInPlaneResonanceIsSetByInertiaAndHoseWind) {
  // at 0.3 Hz (first in-plane mode 0.311 Hz) the basket's drop per metre of exit heave is the
  // sum of the inertial forcing (-m h'' everywhere) and the relative wind -h' on the hose and on
  // the basket; the two models agree term by term (the decomposition of docs/validation.md §6),
  // the hose's relative wind turns the phase by more than 10 deg, the basket's (its drag turned
  // by h'/V) by less than 2 deg
  constexpr double kTermPhaseTolDeg = 0.1;  // between the models, as their totals (0.02 deg)
  constexpr double kHoseWindShiftDeg = 10.0;
  constexpr double kBasketWindShiftDeg = 2.0;
  const Config config = LoadConfigFromString(IllustrativeHose(1e7, kSegments), "fixture.yaml");
  const double omega = 2.0 * M_PI * 0.3;
  std::array<std::array<Complex, 4>, 2> terms{};  // model; total, inertial, hose, basket
  const std::array<RelativeWind, 4> winds = {RelativeWind::kHoseAndBasket, RelativeWind::kNone,
                                             RelativeWind::kHose, RelativeWind::kBasket};
  for (std::size_t w = 0; w < winds.size(); ++w) {
    const Plants plants = MakePlants(config, winds[w]);
    terms[0][w] = FrequencyResponse(plants.modal, omega)(2, 1);
    terms[1][w] = FrequencyResponse(plants.reference, omega)(2, 1);
  }
  for (auto& t : terms) {
    t[2] -= t[1];  // the wind terms without the inertial one
    t[3] -= t[1];
  }
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_LT(std::abs(std::arg(terms[0][k] / terms[1][k])) * 180.0 / M_PI, kTermPhaseTolDeg) << k;
  }
  const Complex total = terms[0][0];
  const double hose_shift = std::arg(total / (total - terms[0][2])) * 180.0 / M_PI;
  const double basket_shift = std::arg(total / (total - terms[0][3])) * 180.0 / M_PI;
  std::printf(
      "[measured] 0.3 Hz drop: total %.3f at %.2f deg; hose wind %.2f deg, basket wind "
      "%.2f deg\n",
      std::abs(total), std::arg(total) * 180.0 / M_PI, hose_shift, basket_shift);
  EXPECT_GT(std::abs(hose_shift), kHoseWindShiftDeg);
  EXPECT_LT(std::abs(basket_shift), kBasketWindShiftDeg);
}

/// Inputs of straight, level flight with the exit moved by h(t) = a e(t) sin(omega t) along y
/// (`axis` 1, sway) or z (`axis` 2, heave) of A relative to still air, e(t) = (1 - cos(pi t/T))/2
/// for t < T = `ramp_s`, then 1: the tanker carries the exit (p, v, a), and its air data turn
/// the free stream by the exit's velocity h' (angle of attack for heave, sideslip for sway) at
/// the TAS |(V, h')|, so that the air meets frame A at -V x_A - h'.
SimInputs ExitMotionInputs(const FlightCondition& flight, int axis, double amplitude, double omega,
                           double ramp_s, double t) {
  SimInputs in = SteadyFlightInputs(flight);
  const double k = M_PI / ramp_s;
  const bool ramping = t < ramp_s;
  const double e = ramping ? 0.5 * (1.0 - std::cos(k * t)) : 1.0;
  const double de = ramping ? 0.5 * k * std::sin(k * t) : 0.0;
  const double dde = ramping ? 0.5 * k * k * std::cos(k * t) : 0.0;
  const double sn = std::sin(omega * t);
  const double cs = std::cos(omega * t);
  const double h = amplitude * e * sn;
  const double h_dot = amplitude * (de * sn + e * omega * cs);
  const double h_ddot = amplitude * (dde * sn + 2.0 * de * omega * cs - e * omega * omega * sn);
  const Vec3 direction = axis == 1 ? Vec3::UnitY() : Vec3::UnitZ();  // A = W heading north
  AircraftKinematics& tk = in.tanker;
  tk.p_WB += h * direction;
  tk.v_WB += h_dot * direction;
  tk.a_WB = h_ddot * direction;
  const double v = flight.true_airspeed_mps;
  tk.true_airspeed_mps = std::hypot(v, h_dot);
  if (axis == 1) {
    tk.beta_rad = std::atan2(h_dot, v);
  } else {
    tk.alpha_rad = flight.angle_of_attack_rad + std::atan2(h_dot, v);
  }
  return in;
}

/// The first harmonic (complex amplitude per unit input, for an input Im(e^{i omega t})) of a
/// signal sampled at times t: least squares of c0 + c_s sin + c_c cos, G = c_s + i c_c.
Complex FirstHarmonic(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d row(1.0, std::sin(omega * t[i]), std::cos(omega * t[i]));
    normal += row * row.transpose();
    rhs += y[i] * row;
  }
  const Eigen::Vector3d c = normal.ldlt().solve(rhs);
  return {c(1), c(2)};
}

/// A run of `sim` under ExitMotionInputs, and the first harmonics per metre of exit motion of
/// the basket's displacement along `axis` and of the root tension over the last `periods`.
struct Harmonics {
  Complex basket;
  Complex tension;
};

Harmonics RunExitMotion(HoseSimulator& sim, const FlightCondition& flight, int axis,
                        double amplitude, double f_hz, int settle_periods, int periods) {
  const double omega = 2.0 * M_PI * f_hz;
  const double period = 1.0 / f_hz;
  const double ramp = 2.0 * period;
  const double dt = sim.dt();
  const int steps = static_cast<int>(std::ceil((ramp + (settle_periods + periods) * period) / dt));
  const int first = steps - static_cast<int>(std::lround(periods * period / dt));
  const Vec3 rest = sim.outputs().p_AD;
  std::vector<double> t, basket, tension;
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(sim.Step(ExitMotionInputs(flight, axis, amplitude, omega, ramp, k * dt)),
              SimStatus::kOk);
    if (k >= first) {
      t.push_back(sim.outputs().sim_time_s);
      basket.push_back(sim.outputs().p_AD(axis) - rest(axis));
      tension.push_back(sim.outputs().tension_root_N);
    }
  }
  return {FirstHarmonic(t, basket, omega) / amplitude,
          FirstHarmonic(t, tension, omega) / amplitude};
}

/// The transfer function as a frame-stepped simulator sees it: inputs held over each frame from
/// its start lag by dt/2 on average (the zero-order hold's delay).
Complex Held(Complex g, double omega, double dt) {
  return g * std::exp(Complex(0.0, -0.5 * omega * dt));
}

/// A run of 0.01 m against the transfer functions: the remaining differences are the
/// integration error ((omega dt)^3 ~ 1e-5), the third-order nonlinearity ((0.1 m / 23 m)^2) and
/// the decay left of the start (exp(-zeta omega t) below 2e-3 after the settling periods).
constexpr double kTimeDomainAmplitudeTol = 5e-3;
constexpr double kTimeDomainPhaseTolDeg = 0.5;
constexpr double kExitAmplitude = 0.01;  // [m]

void ExpectAgrees(Complex run, Complex expected, const char* what) {
  std::printf("[measured] %s: run %.4f at %.2f deg, transfer function %.4f at %.2f deg\n", what,
              std::abs(run), std::arg(run) * 180.0 / M_PI, std::abs(expected),
              std::arg(expected) * 180.0 / M_PI);
  EXPECT_LT(std::abs(std::abs(run / expected) - 1.0), kTimeDomainAmplitudeTol) << what;
  EXPECT_LT(std::abs(std::arg(run / expected)) * 180.0 / M_PI, kTimeDomainPhaseTolDeg) << what;
}

TEST(ModalPlantTimeDomain, RunsOfTheModalSimulatorAgreeWithItsTransferFunctions) {
  const HoseSimParams params = HoseSimParamsFromConfig(
      LoadConfigFromString(IllustrativeHose(1e7, kSegments), "fixture.yaml"));
  ModalSimulator sim(params);
  const LinearPlant plant = ModalPlant(sim.model());
  struct Case {
    int axis;
    double f_hz;
    const char* name;
  };
  // reduced (sanitizers): the two 0.3 Hz cases, a third of the 0.1 Hz case's simulated time each
  const std::vector<Case> cases = test::FullOrReduced<std::vector<Case>>(
      {{2, 0.1, "heave 0.1 Hz"}, {2, 0.3, "heave 0.3 Hz"}, {1, 0.3, "sway 0.3 Hz"}},
      {{2, 0.3, "heave 0.3 Hz"}, {1, 0.3, "sway 0.3 Hz"}});
  for (const Case& c : cases) {
    sim.Reset();
    const Harmonics h = RunExitMotion(sim, params.flight, c.axis, kExitAmplitude, c.f_hz, 8, 3);
    const double omega = 2.0 * M_PI * c.f_hz;
    const auto g = FrequencyResponse(plant, omega);
    const int input = c.axis == 1 ? 0 : 1;
    ExpectAgrees(h.basket, Held(g(c.axis, input), omega, sim.dt()),
                 (std::string(c.name) + " basket").c_str());
    if (c.axis == 2) {
      ExpectAgrees(h.tension, Held(g(kPlantTension, input), omega, sim.dt()),
                   (std::string(c.name) + " root tension").c_str());
    }
  }
}

TEST(ModalPlantTimeDomainLong, RunsOfTheReferenceSimulatorAgreeWithItsTransferFunctions) {
  // label long (~12 s of adaptive integration); N = 20 keeps the run short, and its transfer
  // function is taken at the same N
  constexpr int kRunSegments = 20;
  const HoseSimParams params = HoseSimParamsFromConfig(
      LoadConfigFromString(IllustrativeHose(1e7, kRunSegments), "fixture.yaml"));
  ReferenceSimulator sim(params);
  const LinearPlant plant = ReferencePlant(sim.model(), sim.equilibrium(), sim.SteadyLoads());
  const double omega = 2.0 * M_PI * 0.3;
  const Harmonics h = RunExitMotion(sim, params.flight, 2, kExitAmplitude, 0.3, 8, 3);
  const auto g = FrequencyResponse(plant, omega);
  ExpectAgrees(h.basket, Held(g(2, 1), omega, sim.dt()), "reference heave 0.3 Hz basket");
  ExpectAgrees(h.tension, Held(g(kPlantTension, 1), omega, sim.dt()),
               "reference heave 0.3 Hz root tension");
}

}  // namespace
}  // namespace aar
