#pragma once
/// \file
/// The total air velocity around the tanker (DESIGN §4.1): the free stream plus
/// every enabled contribution, at N points in one call.
///
/// \f[ \mathbf v(\mathbf p) = V \hat x_S + \sum_{k\ \mathrm{enabled}} \Delta\mathbf v_k(\mathbf p)
/// \f] The velocity is that of the air relative to the tanker (a frame translating with it): the
/// free stream \f$ V\hat x_S \f$ runs aft along the free-stream axes S (FreeStreamAxes: x aft
/// along the free stream, z toward gravity, y = z x x to the left), and the loads on a hose
/// element use it minus the element's own velocity relative to the tanker (seed §2.1: "the sum
/// of the velocity contribution from the vortex model and the velocity of the tanker aircraft").
/// Points are given in the tanker body frame T from the tanker reference point; the result is
/// expressed in T, A (core/common/frames.hpp, RotationWA) or W axes as the caller asks.
///
/// Terms (each switched by its flow.<name>.enabled):
///  - kFlowFreeStream: \f$ V \hat x_S \f$;
///  - kFlowTankerWake: the wing-tip vortex pair (core/flow/wake_vortex.hpp);
///  - kFlowSlipstream: the propeller slipstreams (core/flow/slipstream.hpp);
///  - kFlowReceiverBowWave: the receiver's table (core/flow/receiver_table.hpp), at
///    \f$ \mathbf p_R = R_{TR}^T (\mathbf p_T - \mathbf p_{TR}) \f$:
///    \f$ \Delta\mathbf v_T = R_{TR}\, \Delta\mathbf v_R(\mathbf p_R, V_R, \alpha_R, \beta_R)
///    \f$; zero without a receiver and outside its box;
///  - kFlowTurbulence: the Dryden gust (core/flow/turbulence.hpp), frozen along the free stream:
///    at the distance \f$ d = (\mathbf p_T - \mathbf p_{ref,T}) \cdot \hat x_S \f$ aft of the
///    reference point (the hose exit) the gust is DrydenTurbulence::GustAft(state, d), given in
///    the flight-path axes G of turbulence.hpp (x forward along the tanker's velocity through
///    the air, y right, z down; called G here because P is the probe frame):
///    \f$ \hat x_G = -\hat x_S,\ \hat y_G = -\hat y_S,\ \hat z_G = \hat z_S \f$ (G is S
///    turned half a turn about z_S, so it is right-handed too), so
///    \f$ \Delta\mathbf v_T = -u\,\hat x_S - v\,\hat y_S + w\,\hat z_S \f$. Points ahead of
///    the reference (d < 0) see the reference's gust, points beyond the generator's window its
///    last one (GustAft clamps). The gust is a time series: its state belongs to the caller,
///    who advances it once per step (DrydenTurbulence::Advance) outside this call.
///
/// To add a term: its enumerator before kFlowTermCount (the increments output and the workspace
/// grow with it), its immutable parameters and switch in FlowFieldParams (filled from the
/// configuration by FlowFieldParamsFromConfig() of core/config/model_params.hpp), what changes
/// per call in FlowFieldInputs, and one loop over the
/// points in EvaluateFlowField() writing workspace.dv_T[term][i] in T axes; it must stay
/// noexcept and allocation-free.
///
/// Valid range: the union of the terms' ranges. Steady for fixed inputs (the turbulence state
/// is an input): no State and no step limit. EvaluateFlowField() is real-time safe.

#include <array>
#include <memory>
#include <span>

#include "core/common/frames.hpp"
#include "core/flow/receiver_table.hpp"
#include "core/flow/slipstream.hpp"
#include "core/flow/turbulence.hpp"
#include "core/flow/wake_vortex.hpp"

namespace aar {

/// Axes in which EvaluateFlowField() expresses its velocities.
enum class FlowFrame {
  kTanker,  ///< tanker body T
  kAir,     ///< frame A of core/common/frames.hpp (levelled heading: x forward along the
            ///< horizontal projection of x_T, y right, z down along gravity), R_AT = R_WA^T R_WT
            ///< with R_WA = RotationWA(q_WT) (which documents the vertical-nose case)
  kWorld,   ///< world W (NED), through the tanker attitude q_WT
};

/// The contributions, in output order.
enum FlowTerm : int {
  kFlowFreeStream = 0,   ///< V along x_S
  kFlowTankerWake,       ///< wing-tip vortex pair
  kFlowSlipstream,       ///< propeller slipstreams
  kFlowReceiverBowWave,  ///< receiver flow-field table (the bow wave)
  kFlowTurbulence,       ///< Dryden gust, frozen along the free stream
  kFlowTermCount,        ///< number of terms
};

/// Name of a term, for output ("free_stream", "tanker_wake", "slipstream", "bow_wave",
/// "turbulence").
const char* FlowTermName(FlowTerm term) noexcept;

/// Largest number of points per call.
inline constexpr int kMaxFlowPoints = 256;

/// Validated, immutable parameters of the total field at one flight condition.
struct FlowFieldParams {
  double airspeed = 0.0;             ///< tanker true airspeed V [m/s]
  double density = 0.0;              ///< air density rho [kg/m^3]
  bool tanker_wake_enabled = false;  ///< flow.tanker_wake.enabled
  WakeVortexParams tanker_wake;      ///< the vortex pair
  bool slipstream_enabled = false;   ///< flow.slipstream.enabled
  SlipstreamParams slipstream;       ///< the propellers
  bool bow_wave_enabled = false;     ///< flow.receiver_bow_wave.enabled (and a table loaded)
  /// The receiver's flow table (receiver.flow_table), shared by copies of the parameters;
  /// null when the bow wave is off (the term is then zero whatever bow_wave_enabled says).
  std::shared_ptr<const ReceiverFlowTable> receiver_table;
  bool turbulence_enabled = false;  ///< flow.turbulence.enabled
  /// The Dryden generator; the caller's DrydenState must come from its MakeState() and be
  /// advanced by its Advance().
  DrydenTurbulence turbulence{DrydenParams{}};
  Vec3 turbulence_reference_T = Vec3::Zero();  ///< frozen-field origin in T (hose exit) [m]
};

/// What may change from call to call.
struct FlowFieldInputs {
  double alpha = 0.0;                    ///< tanker angle of attack [rad]
  double beta = 0.0;                     ///< tanker sideslip [rad]
  Quat q_WT = Quat::Identity();          ///< tanker attitude (gravity's direction in T
                                         ///< and the A and W outputs use it) [-]
  FlowFrame frame = FlowFrame::kTanker;  ///< axes of the outputs
  bool receiver_present = false;         ///< a receiver is near (else the bow wave is zero)
  Vec3 p_TR = Vec3::Zero();              ///< receiver reference point in T [m]
  Quat q_TR = Quat::Identity();          ///< receiver attitude, R -> T (unit) [-]
  double receiver_airspeed_mps = 0.0;    ///< receiver true airspeed [m/s]
  double receiver_alpha_rad = 0.0;       ///< receiver angle of attack [rad]
  double receiver_beta_rad = 0.0;        ///< receiver sideslip [rad]
  /// The turbulence state (owned and advanced once per step by the caller, made by
  /// params.turbulence.MakeState()); null = no gust.
  const DrydenState* turbulence = nullptr;
};

/// Scratch memory, sized at compile time.
struct FlowFieldWorkspace {
  FreeStreamAxes axes;                                                ///< S's axes in T this call
  std::array<std::array<Vec3, kMaxFlowPoints>, kFlowTermCount> dv_T;  ///< per term (N) [m/s], T
};

/// Outcome of a call.
enum class FlowStatus {
  kOk,                       ///< all outputs written
  kTooManyPoints,            ///< more than kMaxFlowPoints: nothing written
  kSizeMismatch,             ///< an output span's size differs from the points': nothing written
  kTurbulenceStateMismatch,  ///< turbulence on and inputs.turbulence's history is not
                             ///< params.turbulence's size: nothing written
};

/// The increments of every term at one point [m/s] (disabled terms are zero).
using FlowTermIncrements = std::array<Vec3, kFlowTermCount>;

/// The free-stream axes S in T for angle of attack `alpha`, sideslip `beta` [rad] and attitude
/// q_WT: \f$ \hat x_S = -(\cos\alpha\cos\beta, \sin\beta, \sin\alpha\cos\beta)_T \f$,
/// \f$ \hat z_S \f$ gravity's direction made normal to it, \f$ \hat y_S = \hat z_S \times
/// \hat x_S \f$ (S is right-handed, so with x aft and z down its y points to the tanker's left).
/// If gravity is parallel to the free stream, \f$ z_T \f$ stands in for it. Real-time safe.
FreeStreamAxes MakeFreeStreamAxes(double alpha, double beta, const Quat& q_WT) noexcept;

/// Air velocity (free stream plus enabled terms) at the points `p_T` [m] (T, from the tanker
/// reference point) into `v` [m/s], and, when `increments` is not empty, each term's
/// contribution [m/s], all in `inputs.frame` axes. `v` and a non-empty `increments` must have
/// the size of `p_T`. Real-time safe (no allocation, noexcept).
FlowStatus EvaluateFlowField(const FlowFieldParams& params, FlowFieldWorkspace& workspace,
                             const FlowFieldInputs& inputs, std::span<const Vec3> p_T,
                             std::span<Vec3> v, std::span<FlowTermIncrements> increments) noexcept;

}  // namespace aar
