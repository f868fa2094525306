#pragma once
/// \file
/// What a hose simulator is built from: the physics' own parameters, validated and converted once
/// from the configuration by the loading layer (HoseSimParamsFromConfig in
/// core/config/model_params.hpp), so that no simulator keeps or reads a configuration. The flow
/// field inside carries the receiver's table by shared pointer: it is read from disk once, and
/// every model built from copies of these parameters (every re-linearisation) shares it.

#include <string>

#include "core/atmosphere/isa.hpp"
#include "core/common/frames.hpp"
#include "core/drogue/docking.hpp"
#include "core/flow/flow_field.hpp"
#include "core/hose/hose_reel.hpp"
#include "core/hose/modal_model.hpp"
#include "core/hose/reference_model.hpp"

namespace aar {

/// The tanker's configured flight condition: where every simulator starts.
struct FlightCondition {
  double pressure_altitude_m = 3048.0;               ///< pressure altitude [m]
  double true_airspeed_mps = 110.0;                  ///< true airspeed V [m/s]
  double sideslip_rad = 0.0;                         ///< sideslip beta [rad]
  double angle_of_attack_rad = 0.05235987755982989;  ///< alpha: pitch above the velocity [rad]
};

/// When and how the modal model is re-linearised about a new flight condition (the rule of
/// core/sim/linearisation_point.hpp).
struct RelinearisationParams {
  bool enabled = true;               ///< re-linearise when a threshold is crossed [-]
  double airspeed_change_mps = 2.0;  ///< |TAS - TAS_model| that triggers [m/s]
  double gravity_direction_change_rad = 0.05235987755982989;  ///< apparent-gravity turn [rad]
  double load_factor_change = 0.05;  ///< relative change of |g_app| that triggers [-]
  double density_change = 0.02;      ///< |rho - rho_model| / rho_model that triggers [-]
  double filter_time_s = 1.0;        ///< least time constant tau of the condition's filter [s]
  double filter_mode_periods = 1.0;  ///< tau >= this many periods of the lowest mode [-]
  double release_fraction = 0.5;     ///< the trigger disarms below this share of a threshold [-]
  double hold_s = 1.0;               ///< the trigger must stay armed this long to swap [s]
  double min_interval_s = 1.0;       ///< least time between two re-linearisations [s]
  double blend_s =
      0.5;  ///< the outputs fade a swap's strain fit in over this time (0: at once) [s]
};

/// What surrounds the hose: the exit on the tanker, the frame step and the flow field.
struct EnvironmentParams {
  Vec3 exit_T = Vec3(-2.5, 12.4, 1.3);  ///< hose exit H in the tanker body frame T [m]
  double dt_s = 0.01;                   ///< frame step (rates are differenced over it) [s]
  FlowFieldParams flow;                 ///< the flow field at the configured flight condition
};

/// How the modal simulator integrates a frame (core/sim/modal_simulator.hpp).
enum class ModalIntegratorMethod {
  kArkode,  ///< ARKODE ARKStep with the tables (core/solver/imex_integrator.hpp)
  kStages,  ///< the same stages with precomputed operators (core/solver/linear_rk.hpp)
  kHeld,    ///< the remainder held over the frame at its midpoint (core/sim/modal_held_step.hpp)
};

/// The modal model's fixed-step integration: the ARKODE tables that define the method and how
/// the frame is taken with them.
struct ModalIntegratorParams {
  std::string implicit_table = "ARKODE_ARK324L2SA_DIRK_4_2_3";  ///< DIRK table name
  std::string explicit_table = "ARKODE_ARK324L2SA_ERK_4_2_3";   ///< ERK table or ARKODE_ERK_NONE
  ModalIntegratorMethod method = ModalIntegratorMethod::kHeld;  ///< how a frame is integrated
  int remainder_points = 20;  ///< held method: Gauss points of the remainder; 0 = the model's [-]
  int mean_field_stations = 11;  ///< held method: wake/slipstream stations; 0 = every point [-]
};

/// Tolerances of the reference model's adaptive integration.
struct ReferenceIntegratorParams {
  double rtol = 1e-6;  ///< relative tolerance [-]
  double atol = 1e-6;  ///< absolute tolerance (positions, velocities) [m, m/s]
};

/// Everything a hose simulator (modal or reference) is built from; validated, immutable.
struct HoseSimParams {
  std::string source;                     ///< where the parameters came from (messages only)
  FlightCondition flight;                 ///< the configured flight condition
  AtmosphereParams atmosphere;            ///< ISA and its overrides
  EnvironmentParams environment;          ///< exit, frame step, flow field
  ModalModelParams modal;                 ///< modal model at the configured point
  ModalIntegratorParams integrator;       ///< its integration
  RelinearisationParams relinearisation;  ///< its re-linearisation rule
  ReferenceModelParams reference;         ///< the lumped-mass reference model
  ReferenceIntegratorParams reference_integrator;  ///< its integration
  Vec3 probe_tip_R = Vec3(5.6, -0.7, -0.9);        ///< receiver's probe tip in R [m]
  /// The modal outputs flag slack (SimOutputs::slack_predicted) below this share of the steady
  /// root tension [-].
  double slack_tension_fraction = 0.25;
  DockingParams docking;  ///< probe and basket contact, latch (docs/docking.md)
  HoseReelParams reel;    ///< the hose reel and its slack monitor (docs/docking.md)
};

}  // namespace aar
