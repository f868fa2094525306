#pragma once
/// \file
/// The configuration contract (DESIGN.md §7): plain structs with SI defaults, loaded from YAML,
/// validated completely on load. Loading is not real-time safe (it allocates and throws
/// ConfigError); nothing in the step path touches this module except through the validated values.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/flow/slipstream.hpp"
#include "core/flow/turbulence.hpp"
#include "core/flow/wake_vortex.hpp"
#include "core/hose/basis.hpp"
#include "core/sim/sim_params.hpp"

namespace aar {

/// How the node's loop advances.
enum class TimingMode {
  kFree,      ///< free-running on the wall clock
  kLockstep,  ///< exactly one frame per host FrameTick
};

/// Flight condition of the tanker.
struct FlightConfig {
  double altitude_m = 3048.0;        ///< pressure altitude [m]
  double true_airspeed_mps = 110.0;  ///< tanker true airspeed [m/s]
  double sideslip_rad = 0.0;         ///< tanker sideslip beta (key sideslip_deg) [rad]
  double angle_of_attack_rad =
      0.05235987755982989;  ///< tanker angle of attack (key angle_of_attack_deg) [rad]
};

/// Atmosphere: ISA with optional overrides.
struct AtmosphereConfig {
  double temperature_offset_K = 0.0;  ///< ISA temperature deviation [K]
  double density_kg_per_m3 = 0.0;     ///< density override; 0 = ISA [kg/m^3]
};

/// Refuelling hose (between root and coupling).
/// When and how the modal model is re-linearised about a new flight condition (DESIGN §4.9;
/// core/sim/linearisation_point.hpp has the rule).
struct RelinearisationConfig {
  bool enabled = true;               ///< re-linearise when the thresholds are crossed [-]
  double airspeed_change_mps = 2.0;  ///< |TAS - TAS_model| that triggers [m/s]
  double gravity_direction_change_rad =
      0.05235987755982989;           ///< apparent-gravity turn that triggers (key _deg) [rad]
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

struct HoseConfig {
  double length_m = 30.0;                                 ///< deployed length L [m]
  double outer_diameter_m = 0.067;                        ///< outer diameter d (aerodynamic) [m]
  double inner_diameter_m = 0.0508;                       ///< inner (bore) diameter [m]
  double linear_density_kg_per_m = 4.1;                   ///< mass per length, fuel-filled [kg/m]
  double axial_stiffness_N = 1.0e6;                       ///< EA [N]
  double bending_stiffness_N_m2 = 30.0;                   ///< EI [N m^2]
  double tangential_friction_coefficient = 0.0045;        ///< c_ft, seed eq. (1) [-]
  double normal_drag_coefficient = 1.0;                   ///< c_fn, seed eq. (2) [-]
  bool reynolds_dependence = false;                       ///< c_ft, c_fn as functions of Re [-]
  RootCondition root_condition = RootCondition::kPinned;  ///< root boundary condition
  int axial_modes = 6;                                    ///< basis functions along the tangent [-]
  int lateral_modes = 12;          ///< basis functions per transverse direction [-]
  bool normal_mode_basis = false;  ///< basis: eigenfunctions of seed (7) (false) or normal modes
  double slack_tension_fraction = 0.25;  ///< modal slack flag below this share of T_0(0) [-]
  std::string implicit_table = "ARKODE_ARK324L2SA_DIRK_4_2_3";  ///< ARKODE DIRK table name
  std::string explicit_table = "ARKODE_ARK324L2SA_ERK_4_2_3";   ///< ERK table or ARKODE_ERK_NONE
  ModalIntegratorMethod integrator_method = ModalIntegratorMethod::kArkode;  ///< frame integration
  int remainder_points = 28;  ///< held method: Gauss points of the remainder; 0 = the model's [-]
  int mean_field_stations = 11;  ///< held method: wake/slipstream stations; 0 = every point [-]
  RelinearisationConfig relinearisation;  ///< re-linearisation about new flight conditions
};

/// Drogue (basket), a conical rigid body pinned at the coupling point x0 (seed §2.3, §2.4).
struct DrogueConfig {
  double mass_kg = 29.5;                       ///< basket mass m_k [kg]
  double radius_m = 0.305;                     ///< base radius R, S_ref = pi R^2 [m]
  double drag_coefficient = 0.556;             ///< C_d [-]
  double lift_curve_slope_per_rad = 0.382;     ///< C_L,alpha [1/rad]
  double moment_curve_slope_per_rad = -0.174;  ///< C_M,alpha about x0 [1/rad]
  double cg_offset_m = 0.0;                    ///< CG aft of the coupling point along the axis [m]
  std::array<double, 3> inertia_kg_m2 = {1.3, 1.0, 1.0};  ///< [Ixx, Iyy, Izz] about the CG, D axes
  double canopy_offset_m = 0.6;  ///< canopy reference aft of the coupling (its relative wind) [m]
};

/// One propeller of the tanker (slipstream model, seed §2.2).
struct PropellerConfig {
  std::array<double, 3> position_m = {0.0, 0.0, 0.0};  ///< hub in T, from the reference point [m]
  double diameter_m = 4.11;                            ///< disk diameter [m]
  double hub_radius_m = 0.5;                           ///< spinner radius [m]
  RotationSense rotation = RotationSense::kClockwise;  ///< seen from behind
  double shaft_power_W = 2.5e6;                        ///< shaft power P [W]
  double propulsive_efficiency = 0.85;                 ///< eta = T V / P [-]
  double thrust_N = 0.0;                               ///< thrust override; 0 = eta P / V [N]
  double speed_rpm = 1020.0;                           ///< propeller speed (key speed_rpm) [rpm]
};

/// Tanker aircraft.
struct TankerConfig {
  std::string type = "C-130H";                            ///< designation (informative)
  double mass_kg = 60000.0;                               ///< gross mass (lift = weight) [kg]
  double wing_span_m = 40.41;                             ///< wing span b [m]
  double mean_chord_m = 4.01;                             ///< mean geometric chord [m]
  std::array<double, 3> hose_exit_m = {-2.5, 12.4, 1.3};  ///< hose exit in T [m]
  std::vector<PropellerConfig> propellers;                ///< one entry per propeller
};

/// A receiver type's refuelling probe, in its body frame R.
struct ProbeConfig {
  std::array<double, 3> probe_tip_m = {5.6, -0.7, -0.9};  ///< probe tip (nozzle centre) in R [m]
  /// Forward axis of the probe's last part in R (any length; normalised for use) [-].
  std::array<double, 3> probe_axis = {1.0, 0.0, 0.05};
  double probe_tip_radius_m = 0.035;    ///< nozzle head radius [m]
  double probe_shaft_radius_m = 0.035;  ///< radius of the probe's last part [m]
  double probe_shaft_length_m = 0.8;    ///< modelled length of the shaft behind the tip [m]
};

/// A receiver type other than the receiver section's own (receiver.other_types[]): its probe,
/// for the receivers of its ids; every other receiver has the section's probe.
struct ReceiverTypeConfig : ProbeConfig {
  std::string type;      ///< designation (informative)
  std::vector<int> ids;  ///< AircraftState ids of its receivers, each in node.receiver_ids [-]
};

/// Largest number of receiver types besides the receiver section's own [-].
inline constexpr std::size_t kMaxOtherReceiverTypes = 7;

/// Receiver aircraft: the type of every tracked receiver but those of other_types.
struct ReceiverConfig : ProbeConfig {
  std::string type = "JAS 39 Gripen C";         ///< designation (informative)
  std::string flow_table;                       ///< flow-field table path (resolved); "" = none
  std::vector<ReceiverTypeConfig> other_types;  ///< receivers with another probe (at most 7)
};

/// The basket's docking surfaces (core/drogue/docking_geometry.hpp).
struct DockingBasketConfig {
  double rim_radius_m = 0.406;       ///< rim circle radius [m]
  double rim_tube_radius_m = 0.025;  ///< rim tube radius [m]
  double canopy_depth_m = 0.5;       ///< throat entrance to the rim plane [m]
  double throat_radius_m = 0.055;    ///< coupling bore radius [m]
  double throat_depth_m = 0.12;      ///< throat entrance to the latch plane [m]
  double capture_radius_m = 0.015;   ///< tip-centre offset within which the latch engages [m]
};

/// The contact law (core/drogue/docking_contact.hpp).
struct DockingContactConfig {
  double rim_stiffness_N_per_m = 1.0e5;       ///< rim [N/m]
  double canopy_stiffness_N_per_m = 3.0e4;    ///< canopy [N/m]
  double coupling_stiffness_N_per_m = 3.0e5;  ///< throat bore and seat [N/m]
  double restitution = 0.3;                   ///< coefficient of restitution [-]
  double restitution_speed_mps = 1.5;         ///< impact speed it is given at [m/s]
  double friction_coefficient = 0.3;          ///< Coulomb mu [-]
};

/// The latch (core/drogue/coupling_latch.hpp).
struct DockingLatchConfig {
  double min_closure_speed_mps = 1.0;  ///< slowest closure that latches [m/s]
  double max_closure_speed_mps = 2.6;  ///< fastest closure without a whip risk [m/s]
  double disconnect_force_N = 1800.0;  ///< pull-out force of a back-out [N]
  double breakaway_force_N = 4500.0;   ///< pull, or a push's lateral part, that breaks away [N]
  double breakaway_cone_rad = 0.5235987755982988;  ///< largest disconnect pull angle (key _deg)
};

/// The hose reel (core/hose/hose_reel.hpp).
struct DockingReelConfig {
  double set_tension_N = 1100.0;            ///< constant tension it holds [N]
  double response_time_s = 0.1;             ///< tension response time [s]
  double design_stiffness_N_per_m = 500.0;  ///< -dT/dL of the held hose it is tuned for [N/m]
  double max_take_up_rate_mps = 1.5;        ///< largest take-up rate [m/s]
  double max_pay_out_rate_mps = 1.5;        ///< largest pay-out rate [m/s]
  double travel_m = 6.0;                    ///< take-up travel from full trail [m]
  double slack_tension_N = 300.0;           ///< root tension below which the hose is slack [N]
  double rearm_tension_N = 550.0;           ///< root tension that re-arms the whip warning [N]
};

/// Probe-and-drogue docking (DESIGN §4.11).
struct DockingConfig {
  DockingBasketConfig basket;      ///< surfaces
  DockingContactConfig contact;    ///< contact law
  DockingLatchConfig latch;        ///< capture and release
  double approach_radius_m = 1.5;  ///< tip within this of the rim centre: an approach [m]
  DockingReelConfig reel;          ///< hose reel
};

/// Tanker wake (wing-tip vortex pair, seed §2.1).
struct TankerWakeConfig {
  bool enabled = true;                                            ///< switch
  VortexCoreModel core_model = VortexCoreModel::kBurnhamHallock;  ///< core profile
  double core_radius_m = 0.5;                                     ///< initial core radius r_c [m]
  double spanwise_loading_factor = 0.785398163397448;             ///< b0/b, pi/4 for elliptic [-]
  double lift_coefficient = 0.0;         ///< C_L on span x mean chord; 0 = lift equals weight [-]
  double eddy_viscosity_ratio = 2.0e-4;  ///< nu_t / Gamma0 of the core growth (Squire) [-]
  VortexDescentModel descent = VortexDescentModel::kMutualInduction;  ///< vertical drift model
  double descent_rate_mps = 0.0;  ///< drift along gravity when descent is fixed, + down [m/s]
  double origin_x_m = -2.0;       ///< x in T where the lines leave the wing tips [m]
  double origin_z_m = -0.5;       ///< z in T where the lines leave the wing tips [m]
};

/// Propeller slipstream switch.
struct SlipstreamConfig {
  bool enabled = true;  ///< switch
};

/// Receiver bow wave (flow-field table) switch.
struct BowWaveConfig {
  bool enabled = false;  ///< switch; needs receiver.flow_table
};

/// Dryden turbulence.
struct TurbulenceConfig {
  bool enabled = false;                                      ///< switch (off by default)
  TurbulenceSeverity severity = TurbulenceSeverity::kLight;  ///< intensity level
  int seed = 1;                                              ///< random seed [-]
};

/// Flow-field contributions (DESIGN §4.1–4.5).
struct FlowConfig {
  TankerWakeConfig tanker_wake;     ///< wing-tip vortices
  SlipstreamConfig slipstream;      ///< propeller slipstream
  BowWaveConfig receiver_bow_wave;  ///< receiver flow field
  TurbulenceConfig turbulence;      ///< Dryden turbulence
};

/// Real-time settings of the node's loop thread.
struct RealtimeConfig {
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  int priority = 0;          ///< SCHED_FIFO priority 1..99; 0 = leave the scheduler alone
  int cpu = -1;              ///< CPU to pin the loop thread to; -1 = no pinning
};

/// DDS-Security of every program's participant (docs/reliability.md, "DDS-Security"): the builtin
/// PKI-DH authentication, Access-Permissions access control and AES-GCM-GMAC cryptography of
/// Fast DDS. The folder holds what tools/make_security.sh writes: identity_ca.pem,
/// permissions_ca.pem, governance.p7s and, per identity, <identity>_cert.pem,
/// <identity>_key.pem and <identity>_permissions.p7s.
struct SecurityConfig {
  bool enabled = false;   ///< false: plain DDS, as the shipped profiles
  std::string directory;  ///< folder of the security files (resolved); required when enabled
  std::string identity;   ///< "" = the program's own (node, host, ig, operator)
};

/// Largest number of receivers one node tracks (aar::MAX_RECEIVERS of the IDL).
inline constexpr std::size_t kMaxNodeReceivers = 8;

/// The nonlinear reference hose model (DESIGN §4.10, core/hose/reference_model.hpp).
struct ReferenceConfig {
  int segments = 40;                 ///< lumped-mass segments N along the hose [-]
  double rtol = 1e-6;                ///< ARKODE relative tolerance [-]
  double atol = 1e-6;                ///< ARKODE absolute tolerance (positions, velocities) [m, m/s]
  double internal_damping_s = 1e-3;  ///< structural damping time c: T = EA (eps + c deps/dt) [s]
};

/// The real-time node (DESIGN §5).
struct NodeConfig {
  double rate_hz = 100.0;                 ///< simulation frame rate (dt = 1/rate) [Hz]
  double publish_rate_hz = 100.0;         ///< HoseState rate; divides rate_hz [Hz]
  TimingMode timing = TimingMode::kFree;  ///< free-running or lock-step
  RealtimeConfig realtime;                ///< scheduler settings
  int domain_id = 0;                      ///< DDS domain [-]
  int node_id = 1;                        ///< NodeHealth key [-]
  int hose_id = 1;                        ///< key of this node's hose topics [-]
  std::string qos_profile;       ///< Fast DDS XML profile file (resolved); "" = shipped loopback
  double input_timeout_s = 0.5;  ///< input older than this is stale: hold [s]
  double freeze_after_s = 2.0;   ///< stale longer than this: freeze the hose [s]
  double reel_speed_mps = 1.0;   ///< hose reel speed for CMD_SET_HOSE_EXTENSION [m/s]
  double reel_step_m = 0.1;      ///< length change per re-linearisation of the reel [m]
  int tanker_id = 1;             ///< AircraftState.aircraft_id of the tanker [-]
  std::vector<int> receiver_ids = {2};  ///< ids of the receivers tracked (at most 8) [-]
  SecurityConfig security;              ///< DDS-Security of the participants
};

/// The whole configuration.
struct Config {
  std::string source;           ///< file it was loaded from ("" for defaults)
  FlightConfig flight;          ///< flight condition
  AtmosphereConfig atmosphere;  ///< atmosphere overrides
  HoseConfig hose;              ///< hose
  DrogueConfig drogue;          ///< drogue
  TankerConfig tanker;          ///< tanker
  ReceiverConfig receiver;      ///< receiver
  FlowConfig flow;              ///< flow-field switches
  NodeConfig node;              ///< node settings
  ReferenceConfig reference;    ///< nonlinear reference model
  DockingConfig docking;        ///< probe-and-drogue docking
};

/// Loads, overrides and validates a configuration. `overrides` are "dotted.key=value" strings
/// (the --set option), applied after loading and before validation. Relative paths inside the
/// file are resolved against the file's folder. The file must be a regular file of at most
/// kMaxYamlFileBytes (core/config/input_file.hpp) with at least one key; a key given twice is an
/// error. Throws ConfigError. Not real-time safe.
Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides = {});

/// Validates and returns a configuration given as YAML text (`origin` names it in messages).
/// Throws ConfigError. Not real-time safe.
Config LoadConfigFromString(const std::string& yaml_text, const std::string& origin,
                            const std::vector<std::string>& overrides = {});

/// The resolved configuration as YAML text, every key present, in SI units where the key says so.
std::string ConfigToYaml(const Config& config);

/// Sets the one scalar key `dotted` ("hose.normal_drag_coefficient") of `config` from the text
/// `value`, by the schema's rule for that key as a file would have it (type, range, unit
/// scale): a number must be a whole finite number in the file's unit, an integer a whole
/// integer, a switch true or false, a word one of the key's words. Keys that hold a text, a
/// path, a list or a mapping are refused, as are unknown keys; the cross-field rules are checked
/// after the change. On a throw `config` is unchanged. Throws ConfigError naming `origin`, the
/// key, the value and its unit. Not real-time safe.
void SetConfigValue(Config& config, const std::string& dotted, const std::string& value,
                    const std::string& origin);

}  // namespace aar
