#include "core/flow/turbulence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/common/units.hpp"

namespace aar {
namespace {

/// Altitudes of MIL-F-8785C Fig. 7 [ft].
constexpr std::array<double, 12> kFig7Altitude_ft = {500.0,   1750.0,  3750.0,  7500.0,
                                                     15000.0, 25000.0, 35000.0, 45000.0,
                                                     55000.0, 65000.0, 75000.0, 80000.0};
/// MIL-F-8785C Fig. 7, rms intensity [ft/s] at probability of exceedance 10^-2 (light).
constexpr std::array<double, 12> kFig7Light_ftps = {6.6, 6.9, 7.4, 6.7, 4.6, 2.7,
                                                    0.4, 0.0, 0.0, 0.0, 0.0, 0.0};
/// MIL-F-8785C Fig. 7 at 10^-3 (moderate) [ft/s].
constexpr std::array<double, 12> kFig7Moderate_ftps = {8.6, 9.6, 10.6, 10.1, 8.0, 6.6,
                                                       5.0, 4.2, 2.7,  0.0,  0.0, 0.0};
/// MIL-F-8785C Fig. 7 at 10^-5 (severe) [ft/s].
constexpr std::array<double, 12> kFig7Severe_ftps = {15.6, 17.6, 23.0, 23.6, 22.1, 20.0,
                                                     16.0, 15.1, 12.1, 7.9,  6.2,  5.1};
/// Top of the low-altitude model and bottom of the medium/high-altitude model [ft].
constexpr double kLowAltitudeTop_ft = 1000.0;
constexpr double kHighAltitudeBottom_ft = 2000.0;
/// Medium/high-altitude scale length (MIL-F-8785C §3.7.2.3) [ft].
constexpr double kHighAltitudeScale_ft = 1750.0;
/// Lowest height used by the low-altitude formulas [ft].
constexpr double kLowestHeight_ft = 10.0;

/// Linear interpolation in MIL-F-8785C Fig. 7, clamped at the ends [ft/s].
double Fig7(const std::array<double, 12>& sigma, double h_ft) noexcept {
  if (h_ft <= kFig7Altitude_ft.front()) return sigma.front();
  if (h_ft >= kFig7Altitude_ft.back()) return sigma.back();
  std::size_t i = 0;
  while (kFig7Altitude_ft[i + 1] < h_ft) ++i;
  const double t = (h_ft - kFig7Altitude_ft[i]) / (kFig7Altitude_ft[i + 1] - kFig7Altitude_ft[i]);
  return sigma[i] + t * (sigma[i + 1] - sigma[i]);
}

/// Low-altitude intensities and scales at height h [ft] (MIL-F-8785C §3.7.2.1) [ft/s, ft].
DrydenScales LowAltitude(TurbulenceSeverity severity, double h_ft) noexcept {
  const double w20_kt = severity == TurbulenceSeverity::kLight      ? 15.0
                        : severity == TurbulenceSeverity::kModerate ? 30.0
                                                                    : 45.0;
  const double h = std::max(h_ft, kLowestHeight_ft);
  const double sigma_w = 0.1 * w20_kt * kKnotToMps / kFootToMetre;
  const double f = 0.177 + 0.000823 * h;
  const double sigma_uv = sigma_w / std::pow(f, 0.4);
  const double l_uv = h / std::pow(f, 1.2);
  return {Vec3(sigma_uv, sigma_uv, sigma_w), Vec3(l_uv, l_uv, h)};
}

/// Medium/high-altitude intensities and scales at altitude h [ft] [ft/s, ft].
DrydenScales HighAltitude(TurbulenceSeverity severity, double h_ft) noexcept {
  const auto& table = severity == TurbulenceSeverity::kLight      ? kFig7Light_ftps
                      : severity == TurbulenceSeverity::kModerate ? kFig7Moderate_ftps
                                                                  : kFig7Severe_ftps;
  const double sigma = Fig7(table, h_ft);
  return {Vec3::Constant(sigma), Vec3::Constant(kHighAltitudeScale_ft)};
}

/// Regularised lower incomplete gamma function P(n, z) for integer n >= 1, z >= 0, accurate
/// for small z (series) and large z (complement) [-].
double GammaP(int n, double z) noexcept {
  if (z < 1.0) {
    // e^{-z} sum_{j >= n} z^j / j!
    double term = 1.0;
    for (int j = 1; j <= n; ++j) term *= z / j;
    double sum = 0.0;
    for (int j = n; j < n + 40 && term > 0.0; ++j) {
      sum += term;
      term *= z / (j + 1);
    }
    return std::exp(-z) * sum;
  }
  double term = 1.0;
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    sum += term;
    term *= z / (j + 1);
  }
  return 1.0 - std::exp(-z) * sum;
}

/// Exact discretisation of 1/(1 + tau s) scaled to rms sigma (state x1 only).
DrydenFilter LongitudinalFilter(double sigma, double tau, double dt) {
  const double k = 1.0 / tau;
  const double z = 2.0 * k * dt;
  DrydenFilter f;
  f.phi(0, 0) = std::exp(-k * dt);
  f.p(0, 0) = 0.5 * tau;                            // stationary variance of dx = -k x dt + dW
  f.g(0, 0) = std::sqrt(GammaP(1, z) / (2.0 * k));  // int_0^dt e^{-2ks} ds
  f.c(0) = sigma / std::sqrt(f.p(0, 0));
  return f;
}

/// Exact discretisation of (1 + sqrt(3) tau s)/(1 + tau s)^2 scaled to rms sigma: states
/// dx1 = -k x1 dt + dW, dx2 = k (x1 - x2) dt, output c1 x1 + c2 x2 with c2 = c1 (1/sqrt(3) - 1).
DrydenFilter LateralFilter(double sigma, double tau, double dt) {
  const double k = 1.0 / tau;
  const double z = 2.0 * k * dt;
  DrydenFilter f;
  const double e = std::exp(-k * dt);
  f.phi << e, 0.0, k * dt * e, e;
  // stationary covariance from A P + P A^T + B B^T = 0
  f.p << 0.5 * tau, 0.25 * tau, 0.25 * tau, 0.25 * tau;
  // Q = int_0^dt e^{As} B B^T e^{A^T s} ds with e^{As} B = e^{-ks} (1, k s)
  const double q11 = GammaP(1, z) / (2.0 * k);
  const double q12 = k * GammaP(2, z) / (4.0 * k * k);
  const double q22 = k * k * GammaP(3, z) / (4.0 * k * k * k);
  f.g(0, 0) = std::sqrt(q11);
  f.g(1, 0) = q12 / f.g(0, 0);
  f.g(1, 1) = std::sqrt(std::max(0.0, q22 - f.g(1, 0) * f.g(1, 0)));
  Eigen::RowVector2d c(1.0, 1.0 / std::numbers::sqrt3 - 1.0);
  const double variance = c * f.p * c.transpose();
  f.c = c * (sigma / std::sqrt(variance));
  return f;
}

}  // namespace

DrydenScales DrydenScalesAt(TurbulenceSeverity severity, double altitude) noexcept {
  const double h_ft = altitude / kFootToMetre;
  DrydenScales s;
  if (h_ft <= kLowAltitudeTop_ft) {
    s = LowAltitude(severity, h_ft);
  } else if (h_ft >= kHighAltitudeBottom_ft) {
    s = HighAltitude(severity, h_ft);
  } else {
    const DrydenScales lo = LowAltitude(severity, kLowAltitudeTop_ft);
    const DrydenScales hi = HighAltitude(severity, kHighAltitudeBottom_ft);
    const double t = (h_ft - kLowAltitudeTop_ft) / (kHighAltitudeBottom_ft - kLowAltitudeTop_ft);
    s.sigma = lo.sigma + t * (hi.sigma - lo.sigma);
    s.scale_length = lo.scale_length + t * (hi.scale_length - lo.scale_length);
  }
  // feet to metres
  s.sigma *= kFootToMetre;
  s.scale_length *= kFootToMetre;
  return s;
}

DrydenParams DrydenParams::Make(const DrydenScales& scales, double airspeed, double dt,
                                double max_distance_m, std::uint64_t seed) {
  auto bad = [](const std::string& what) { return std::invalid_argument("DrydenParams: " + what); };
  if (!(airspeed > 0.0) || !std::isfinite(airspeed)) throw bad("airspeed must be positive");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw bad("dt must be positive");
  if (!(max_distance_m >= 0.0) || !std::isfinite(max_distance_m)) {
    throw bad("max_distance_m must be non-negative");
  }
  if (!(scales.sigma.minCoeff() >= 0.0) || !scales.sigma.allFinite()) {
    throw bad("intensities must be non-negative");
  }
  if (!(scales.scale_length.minCoeff() > 0.0) || !scales.scale_length.allFinite()) {
    throw bad("scale lengths must be positive");
  }
  if (max_distance_m / (airspeed * dt) > 1e7) throw bad("frozen-field window too long");
  DrydenParams p;
  p.scales = scales;
  p.airspeed = airspeed;
  p.dt = dt;
  p.max_distance_m = max_distance_m;
  p.seed = seed;
  return p;
}

double NormalGenerator::operator()() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * kTwoToMinus53;
  const double u2 = (static_cast<double>(engine_() >> 11) + 0.5) * kTwoToMinus53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(angle);
  has_spare_ = true;
  return r * std::cos(angle);
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& params) : params_(params) {
  const Vec3 tau = params.scales.scale_length / params.airspeed;
  filters_[0] = LongitudinalFilter(params.scales.sigma.x(), tau.x(), params.dt);
  filters_[1] = LateralFilter(params.scales.sigma.y(), tau.y(), params.dt);
  filters_[2] = LateralFilter(params.scales.sigma.z(), tau.z(), params.dt);
  history_size_ =
      static_cast<std::size_t>(std::ceil(params.max_distance_m / (params.airspeed * params.dt))) +
      2;
}

DrydenState DrydenTurbulence::MakeState() const { return MakeState(params_.seed); }

DrydenState DrydenTurbulence::MakeState(std::uint64_t seed) const {
  DrydenState s;
  s.normal = NormalGenerator(seed);
  // stationary start: x ~ N(0, P) through the Cholesky factor of P
  for (std::size_t c = 0; c < 3; ++c) {
    const Eigen::Matrix2d& p = filters_[c].p;
    const double l11 = std::sqrt(p(0, 0));
    const double l21 = p(1, 0) / l11;
    const double l22 = std::sqrt(std::max(0.0, p(1, 1) - l21 * l21));
    const double n1 = s.normal();
    const double n2 = s.normal();
    s.x[c] = Eigen::Vector2d(l11 * n1, l21 * n1 + l22 * n2);
  }
  // fill the frozen-field window with the gusts that passed the reference before t = 0
  s.history.assign(history_size_, Vec3::Zero());
  s.head = history_size_ - 1;
  for (std::size_t k = 0; k < history_size_; ++k) Advance(s);
  s.steps = 0;
  return s;
}

void DrydenTurbulence::Advance(DrydenState& state) const noexcept {
  Vec3 gust;
  for (std::size_t c = 0; c < 3; ++c) {
    const DrydenFilter& f = filters_[c];
    const Eigen::Vector2d n(state.normal(), state.normal());
    state.x[c] = f.phi * state.x[c] + f.g * n;
    gust[static_cast<Eigen::Index>(c)] = f.c * state.x[c];
  }
  state.head = state.head + 1 == state.history.size() ? 0 : state.head + 1;
  state.history[state.head] = gust;
  ++state.steps;
}

Vec3 DrydenTurbulence::GustAft(const DrydenState& state, double distance_aft_m) const noexcept {
  const double x = std::clamp(distance_aft_m, 0.0, params_.max_distance_m);
  const double lag = x / (params_.airspeed * params_.dt);  // samples back [-]
  const double whole = std::floor(lag);
  const auto i = static_cast<std::size_t>(whole);
  const double f = lag - whole;
  const std::size_t n = state.history.size();
  const std::size_t a = (state.head + n - i) % n;
  const std::size_t b = (state.head + n - i - 1) % n;
  return (1.0 - f) * state.history[a] + f * state.history[b];
}

void DrydenTurbulence::GustsAft(const DrydenState& state, std::span<const double> distances_aft_m,
                                std::span<Vec3> gusts) const noexcept {
  if (gusts.size() != distances_aft_m.size()) return;
  const std::size_t n = state.history.size();
  if (n < 2) {  // not a state of this generator (MakeState keeps at least two samples)
    for (Vec3& g : gusts) g.setZero();
    return;
  }
  const std::size_t head = state.head;
  for (std::size_t k = 0; k < gusts.size(); ++k) {
    const double x = std::clamp(distances_aft_m[k], 0.0, params_.max_distance_m);
    const double lag = x / (params_.airspeed * params_.dt);  // samples back [-]
    const double whole = std::floor(lag);
    const auto i = std::min(static_cast<std::size_t>(whole), n - 2);
    const double f = lag - whole;
    // (head + n - i) % n and (head + n - i - 1) % n of GustAft, for i <= n - 2
    const std::size_t a = head >= i ? head - i : head + n - i;
    const std::size_t b = a == 0 ? n - 1 : a - 1;
    gusts[k] = (1.0 - f) * state.history[a] + f * state.history[b];
  }
}

}  // namespace aar
