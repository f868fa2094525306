#include "core/config/model_params.hpp"

#include <cstdint>
#include <memory>
#include <utility>

#include "core/common/units.hpp"
#include "core/config/docking_config.hpp"
#include "core/config/receiver_table_file.hpp"

namespace aar {

AtmosphereParams AtmosphereParamsFromConfig(const Config& config) {
  AtmosphereParams a;
  a.temperature_offset_K = config.atmosphere.temperature_offset_K;
  a.density_override = config.atmosphere.density_kg_per_m3;
  return a;
}

FlightCondition FlightConditionFromConfig(const Config& config) {
  FlightCondition f;
  f.pressure_altitude_m = config.flight.altitude_m;
  f.true_airspeed_mps = config.flight.true_airspeed_mps;
  f.sideslip_rad = config.flight.sideslip_rad;
  f.angle_of_attack_rad = config.flight.angle_of_attack_rad;
  return f;
}

WakeVortexSpec WakeVortexSpecFromConfig(const Config& config) {
  const TankerWakeConfig& w = config.flow.tanker_wake;
  WakeVortexSpec s;
  s.tanker_mass = config.tanker.mass_kg;
  s.wing_span = config.tanker.wing_span_m;
  s.mean_chord = config.tanker.mean_chord_m;
  s.core_model = w.core_model;
  s.core_radius = w.core_radius_m;
  s.spanwise_loading_factor = w.spanwise_loading_factor;
  s.lift_coefficient = w.lift_coefficient;
  s.eddy_viscosity_ratio = w.eddy_viscosity_ratio;
  s.descent = w.descent;
  s.descent_rate = w.descent_rate_mps;
  s.origin_x = w.origin_x_m;
  s.origin_z = w.origin_z_m;
  return s;
}

std::vector<PropellerSpec> PropellerSpecsFromConfig(const Config& config) {
  std::vector<PropellerSpec> out;
  for (const PropellerConfig& c : config.tanker.propellers) {
    PropellerSpec p;
    p.p_T_hub = Vec3(c.position_m[0], c.position_m[1], c.position_m[2]);
    p.diameter = c.diameter_m;
    p.hub_radius = c.hub_radius_m;
    p.rotation = c.rotation;
    p.shaft_power = c.shaft_power_W;
    p.propulsive_efficiency = c.propulsive_efficiency;
    p.thrust = c.thrust_N;
    p.rotation_rate = c.speed_rpm * kRpmToRadPerS;
    out.push_back(p);
  }
  return out;
}

DrydenParams DrydenParamsFromConfig(const Config& config) {
  constexpr double kNoseRegion_m = 20.0;  // beyond the drogue: the receiver's flow-table box
  return DrydenParams::Make(
      DrydenScalesAt(config.flow.turbulence.severity, config.flight.altitude_m),
      config.flight.true_airspeed_mps, 1.0 / config.node.rate_hz,
      config.hose.length_m + kNoseRegion_m,
      static_cast<std::uint64_t>(config.flow.turbulence.seed));
}

FlowFieldParams FlowFieldParamsFromConfig(const Config& config) {
  return FlowFieldParamsFromConfig(config, nullptr);
}

FlowFieldParams FlowFieldParamsFromConfig(const Config& config,
                                          std::shared_ptr<const ReceiverFlowTable> table) {
  FlowFieldParams p;
  p.airspeed = config.flight.true_airspeed_mps;
  p.density = Isa(AtmosphereParamsFromConfig(config), config.flight.altitude_m).density;
  p.tanker_wake_enabled = config.flow.tanker_wake.enabled;
  p.tanker_wake = MakeWakeVortexParams(WakeVortexSpecFromConfig(config), p.density, p.airspeed);
  p.slipstream_enabled = config.flow.slipstream.enabled && !config.tanker.propellers.empty();
  if (p.slipstream_enabled) {
    p.slipstream = MakeSlipstreamParams(PropellerSpecsFromConfig(config), p.density, p.airspeed);
  }
  if (config.flow.receiver_bow_wave.enabled) {
    // an empty path is rejected by the configuration's cross-field rules
    p.receiver_table = table != nullptr ? std::move(table)
                                        : std::make_shared<const ReceiverFlowTable>(
                                              LoadReceiverFlowTable(config.receiver.flow_table));
    p.bow_wave_enabled = true;
  }
  p.turbulence_enabled = config.flow.turbulence.enabled;
  p.turbulence = DrydenTurbulence(DrydenParamsFromConfig(config));
  p.turbulence_reference_T = Vec3(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
                                  config.tanker.hose_exit_m[2]);
  return p;
}

SteadyStateParams SteadyStateParamsFromConfig(const Config& config) {
  SteadyStateParams p;
  const AirProperties air = Isa(AtmosphereParamsFromConfig(config), config.flight.altitude_m);
  p.length = config.hose.length_m;
  p.linear_density = config.hose.linear_density_kg_per_m;
  p.axial_stiffness = config.hose.axial_stiffness_N;
  p.hose_aero.outer_diameter = config.hose.outer_diameter_m;
  p.hose_aero.c_ft = config.hose.tangential_friction_coefficient;
  p.hose_aero.c_fn = config.hose.normal_drag_coefficient;
  p.hose_aero.reynolds_dependence = config.hose.reynolds_dependence;
  p.drogue.mass = config.drogue.mass_kg;
  p.drogue.radius = config.drogue.radius_m;
  p.drogue.drag_coefficient = config.drogue.drag_coefficient;
  p.drogue.lift_slope = config.drogue.lift_curve_slope_per_rad;
  p.drogue.moment_slope = config.drogue.moment_curve_slope_per_rad;
  p.drogue.cg_offset = config.drogue.cg_offset_m;
  p.air = {air.density, air.viscosity};
  p.airspeed = config.flight.true_airspeed_mps;
  p.sideslip = config.flight.sideslip_rad;
  return p;
}

ModalModelParams ModalModelParamsFromConfig(const Config& config) {
  ModalModelParams p;
  p.steady = SteadyStateParamsFromConfig(config);
  p.bending_stiffness = config.hose.bending_stiffness_N_m2;
  p.root = config.hose.root_condition;
  p.axial_functions = config.hose.axial_modes;
  p.lateral_functions = config.hose.lateral_modes;
  p.inertia_cg_D = Vec3(config.drogue.inertia_kg_m2[0], config.drogue.inertia_kg_m2[1],
                        config.drogue.inertia_kg_m2[2]);
  p.canopy_offset = config.drogue.canopy_offset_m;
  p.basis = config.hose.normal_mode_basis ? ModalBasisKind::kNormalModes
                                          : ModalBasisKind::kEigenfunctions;
  return p;
}

ReferenceModelParams ReferenceModelParamsFromConfig(const Config& config) {
  ReferenceModelParams p;
  p.steady = SteadyStateParamsFromConfig(config);
  p.bending_stiffness = config.hose.bending_stiffness_N_m2;
  p.root = config.hose.root_condition;
  p.inertia_cg_D = Vec3(config.drogue.inertia_kg_m2[0], config.drogue.inertia_kg_m2[1],
                        config.drogue.inertia_kg_m2[2]);
  p.canopy_offset = config.drogue.canopy_offset_m;
  p.segments = config.reference.segments;
  p.internal_damping = config.reference.internal_damping_s;
  return p;
}

RelinearisationParams RelinearisationParamsFromConfig(const Config& config) {
  const RelinearisationConfig& c = config.hose.relinearisation;
  RelinearisationParams r;
  r.enabled = c.enabled;
  r.airspeed_change_mps = c.airspeed_change_mps;
  r.gravity_direction_change_rad = c.gravity_direction_change_rad;
  r.load_factor_change = c.load_factor_change;
  r.density_change = c.density_change;
  r.filter_time_s = c.filter_time_s;
  r.filter_mode_periods = c.filter_mode_periods;
  r.release_fraction = c.release_fraction;
  r.hold_s = c.hold_s;
  r.min_interval_s = c.min_interval_s;
  r.blend_s = c.blend_s;
  return r;
}

HoseSimParams HoseSimParamsFromConfig(const Config& config) {
  return HoseSimParamsFromConfig(config, nullptr);
}

HoseSimParams HoseSimParamsFromConfig(const Config& config,
                                      std::shared_ptr<const ReceiverFlowTable> table) {
  HoseSimParams p;
  p.source = config.source;
  p.flight = FlightConditionFromConfig(config);
  p.atmosphere = AtmosphereParamsFromConfig(config);
  p.environment.exit_T = Vec3(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
                              config.tanker.hose_exit_m[2]);
  p.environment.dt_s = 1.0 / config.node.rate_hz;
  p.environment.flow = FlowFieldParamsFromConfig(config, std::move(table));
  p.modal = ModalModelParamsFromConfig(config);
  p.integrator.implicit_table = config.hose.implicit_table;
  p.integrator.explicit_table = config.hose.explicit_table;
  p.integrator.method = config.hose.integrator_method;
  p.integrator.remainder_points = config.hose.remainder_points;
  p.integrator.mean_field_stations = config.hose.mean_field_stations;
  p.relinearisation = RelinearisationParamsFromConfig(config);
  p.reference = ReferenceModelParamsFromConfig(config);
  p.reference_integrator.rtol = config.reference.rtol;
  p.reference_integrator.atol = config.reference.atol;
  p.probe_tip_R = Vec3(config.receiver.probe_tip_m[0], config.receiver.probe_tip_m[1],
                       config.receiver.probe_tip_m[2]);
  p.docking = DockingParamsFromConfig(config);
  p.reel = HoseReelParamsFromConfig(config);
  p.slack_tension_fraction = config.hose.slack_tension_fraction;
  return p;
}

}  // namespace aar
