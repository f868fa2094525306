#pragma once
/// \file
/// Dryden turbulence (DESIGN §4.5), MIL-F-8785C §3.7 / MIL-HDBK-1797 Appendix A forms, as exact
/// discrete-time filters of white noise, frozen along the hose (Taylor's hypothesis).
///
/// Spectra in spatial frequency \f$\Omega\f$ [rad/m] (MIL-F-8785C Table IV, Dryden form):
/// \f[ \Phi_u = \sigma_u^2 \frac{2 L_u}{\pi} \frac{1}{1 + (L_u\Omega)^2}, \qquad
///     \Phi_{v,w} = \sigma^2 \frac{L}{\pi} \frac{1 + 3 (L\Omega)^2}{(1 + (L\Omega)^2)^2}, \f]
/// i.e. autocorrelations along the flight path \f$R_u(\xi) = \sigma_u^2 e^{-\xi/L_u}\f$ and
/// \f$R_{v,w}(\xi) = \sigma^2 e^{-\xi/L}(1 - \xi/(2L))\f$. With \f$\tau = L/V\f$ the time
/// processes are the outputs of \f$H_u = 1/(1 + \tau s)\f$ and
/// \f$H_{v,w} = (1 + \sqrt{3}\tau s)/(1 + \tau s)^2\f$ driven by white noise. Each is realised as a
/// linear stochastic system \f$dx = A x\,dt + B\,dW\f$ sampled exactly at the fixed step:
/// \f$x_{k+1} = \Phi x_k + G n_k\f$, \f$\Phi = e^{A\,\Delta t}\f$, \f$G G^T = P - \Phi P \Phi^T\f$
/// with P the stationary covariance (\f$A P + P A^T + B B^T = 0\f$), so the samples have
/// exactly the Dryden covariance at every lag, for any step (no discretisation error).
///
/// Intensities and scales (MIL-F-8785C §3.7.2.1 to §3.7.2.3, MIL-HDBK-1797 Fig. 262-263):
///  - h <= 1000 ft (low altitude): \f$L_w = h\f$, \f$L_u = L_v = h/(0.177 + 0.000823 h)^{1.2}\f$
///    [ft], \f$\sigma_w = 0.1 W_{20}\f$, \f$\sigma_u = \sigma_v = \sigma_w/(0.177 + 0.000823
///    h)^{0.4}\f$, with the wind speed at 20 ft \f$W_{20}\f$ = 15, 30, 45 kt for light,
///    moderate, severe; h is clamped to at least 10 ft.
///  - h >= 2000 ft (medium/high altitude): \f$L_u = L_v = L_w = 1750\f$ ft and
///    \f$\sigma_u = \sigma_v = \sigma_w\f$ from MIL-F-8785C Fig. 7 (probability of exceedance
///    10^-2 light, 10^-3 moderate, 10^-5 severe; linear in altitude between the figure's points,
///    clamped at its ends).
///  - in between: both intensities and scales interpolated linearly in altitude.
/// Altitude is taken as height above ground equal to the configured pressure altitude (a tanker
/// over flat terrain at sea level).
///
/// Frozen field: the gust at distance x aft of the reference point along the flight path at time
/// t is the reference's gust at t - x/V. The generator keeps the last samples in a history sized
/// at construction and interpolates linearly between them (exact at multiples of V dt).
/// Valid while the turbulence intensity is small against V (MIL-F-8785C §3.7.2) and for
/// distances up to Params::max_distance_m. Any fixed step; the step is part of the parameters.
/// Advance and the lookups are real-time safe (noexcept, no allocation).

#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "core/common/frames.hpp"

namespace aar {

/// Turbulence severity (MIL-HDBK-1797 probability-of-exceedance levels).
enum class TurbulenceSeverity { kLight, kModerate, kSevere };

/// Dryden intensities and scale lengths at one altitude.
struct DrydenScales {
  Vec3 sigma = Vec3::Zero();         ///< rms gust (u, v, w) [m/s]
  Vec3 scale_length = Vec3::Ones();  ///< scale lengths (L_u, L_v, L_w) [m]
};

/// MIL-F-8785C intensities and scale lengths for `severity` at `altitude` [m] (see the file
/// comment). Real-time safe.
DrydenScales DrydenScalesAt(TurbulenceSeverity severity, double altitude) noexcept;

/// Validated, immutable parameters of a Dryden generator.
struct DrydenParams {
  DrydenScales scales;           ///< intensities and scale lengths
  double airspeed = 110.0;       ///< true airspeed V (frozen-field speed) [m/s]
  double dt = 0.01;              ///< fixed step of Advance [s]
  double max_distance_m = 60.0;  ///< farthest point aft that is looked up [m]
  std::uint64_t seed = 1;        ///< random seed [-]

  /// Builds validated parameters; throws std::invalid_argument on a non-positive airspeed, step or
  /// scale, a negative intensity or distance. Not real-time safe.
  static DrydenParams Make(const DrydenScales& scales, double airspeed, double dt,
                           double max_distance_m, std::uint64_t seed);
};

/// Standard normal numbers from a std::mt19937_64 by the Box-Muller transform (defined sequence:
/// uniform u = (bits >> 11 + 1/2) 2^-53 in (0, 1); pairs (r cos, r sin), the second kept).
class NormalGenerator {
 public:
  /// Generator seeded with `seed`.
  explicit NormalGenerator(std::uint64_t seed) : engine_(seed) {}
  /// Next standard normal number. Real-time safe.
  double operator()() noexcept;

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// One Dryden component as an exact discrete linear system of order 1 (u) or 2 (v, w).
struct DrydenFilter {
  Eigen::Matrix2d phi = Eigen::Matrix2d::Zero();      ///< state transition over dt [-]
  Eigen::Matrix2d g = Eigen::Matrix2d::Zero();        ///< noise gain (Cholesky factor) [m/s]
  Eigen::RowVector2d c = Eigen::RowVector2d::Zero();  ///< output row [-]
  Eigen::Matrix2d p = Eigen::Matrix2d::Zero();        ///< stationary state covariance [(m/s)^2]
};

/// Everything a Dryden generator integrates (a copyable value: snapshot, rollback and replay
/// are assignments). Made by DrydenTurbulence::MakeState().
struct DrydenState {
  NormalGenerator normal{1};           ///< the noise source
  std::array<Eigen::Vector2d, 3> x{};  ///< filter states of u, v, w [m/s]
  std::vector<Vec3> history;           ///< ring buffer of reference gusts (n_history) [m/s]
  std::size_t head = 0;                ///< index of the newest sample in history [-]
  std::uint64_t steps = 0;             ///< steps taken since MakeState [-]
};

/// Dryden turbulence generator: validated parameters and the exact filters derived from them.
class DrydenTurbulence {
 public:
  /// Filters from `params`. Not real-time safe.
  explicit DrydenTurbulence(const DrydenParams& params);

  /// A state drawn from the stationary distribution (so the statistics hold from the first
  /// sample), history filled by running the filters over the frozen-field window. Allocates the
  /// history (n_history = ceil(max_distance / (V dt)) + 2 samples). Not real-time safe.
  [[nodiscard]] DrydenState MakeState() const;
  /// The same with the noise sequence of `seed` instead of params().seed: the seed belongs to the
  /// state, so runs over many seeds share one generator (and one model). Not real-time safe.
  [[nodiscard]] DrydenState MakeState(std::uint64_t seed) const;

  /// Advances `state` by one step dt: the reference gust moves one sample on. Real-time safe.
  void Advance(DrydenState& state) const noexcept;

  /// Gust velocity at the reference point now [m/s], in flight-path axes (x forward along the
  /// air-relative velocity, y right, z down). Real-time safe.
  [[nodiscard]] static Vec3 Gust(const DrydenState& state) noexcept {
    return state.history[state.head];
  }

  /// Gust velocity [m/s] (flight-path axes) at a point `distance_aft_m` [m] behind the reference
  /// along the flight path: the reference's gust delayed by distance/V, linear between samples;
  /// distance clamped to [0, max_distance_m]. Real-time safe.
  [[nodiscard]] Vec3 GustAft(const DrydenState& state, double distance_aft_m) const noexcept;

  /// GustAft at each of `distances_aft_m` [m] into `gusts` [m/s] (same size; nothing is written
  /// otherwise), bit-identical to it. Real-time safe.
  void GustsAft(const DrydenState& state, std::span<const double> distances_aft_m,
                std::span<Vec3> gusts) const noexcept;

  /// The parameters.
  [[nodiscard]] const DrydenParams& params() const noexcept { return params_; }

  /// The exact discrete filters of u, v, w.
  [[nodiscard]] const std::array<DrydenFilter, 3>& filters() const noexcept { return filters_; }

  /// Samples kept in the frozen-field history [-].
  [[nodiscard]] std::size_t history_size() const noexcept { return history_size_; }

 private:
  DrydenParams params_;
  std::array<DrydenFilter, 3> filters_;  // u, v, w
  std::size_t history_size_ = 0;
};

}  // namespace aar
