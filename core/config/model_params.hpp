#pragma once
/// \file
/// The loading layer's conversion of a validated configuration into the physics' and the
/// simulators' own parameter types (each component takes only its own Params; none sees a
/// Config). Everything read from disk along the way (the receiver's flow table) is read here,
/// once. Not real-time safe.

#include <memory>
#include <vector>

#include "core/atmosphere/isa.hpp"
#include "core/config/config.hpp"
#include "core/flow/flow_field.hpp"
#include "core/flow/slipstream.hpp"
#include "core/flow/turbulence.hpp"
#include "core/flow/wake_vortex.hpp"
#include "core/hose/modal_model.hpp"
#include "core/hose/reference_model.hpp"
#include "core/hose/steady_state.hpp"
#include "core/sim/sim_params.hpp"

namespace aar {

/// ISA overrides (atmosphere.*).
AtmosphereParams AtmosphereParamsFromConfig(const Config& config);

/// The configured flight condition (flight.*).
FlightCondition FlightConditionFromConfig(const Config& config);

/// The vortex pair's inputs (tanker.mass_kg, wing_span_m, mean_chord_m, flow.tanker_wake.*).
WakeVortexSpec WakeVortexSpecFromConfig(const Config& config);

/// The propellers (tanker.propellers, speeds converted to rad/s).
std::vector<PropellerSpec> PropellerSpecsFromConfig(const Config& config);

/// The Dryden generator: severity and seed from flow.turbulence, scales at flight.altitude_m,
/// V = flight.true_airspeed_mps, dt = 1/node.rate_hz, and a frozen-field window of hose.length_m
/// + 20 m (the hose plus the receiver's nose region). Throws std::invalid_argument.
DrydenParams DrydenParamsFromConfig(const Config& config);

/// The total flow field at the configured flight condition (ISA density at flight.altitude_m with
/// the atmosphere overrides, V = flight.true_airspeed_mps); loads receiver.flow_table when
/// flow.receiver_bow_wave.enabled; the Dryden generator always (so that the switch alone turns it
/// on) with its reference at tanker.hose_exit_m. Throws ConfigError, or InputError for an
/// unreadable or malformed table.
FlowFieldParams FlowFieldParamsFromConfig(const Config& config);

/// The same with the receiver's table given (`table`, already loaded from receiver.flow_table)
/// instead of read again; null reads it as FlowFieldParamsFromConfig(config) does.
FlowFieldParams FlowFieldParamsFromConfig(const Config& config,
                                          std::shared_ptr<const ReceiverFlowTable> table);

/// Steady-state parameters (ISA at flight.altitude_m with the atmosphere overrides,
/// flight.true_airspeed_mps, flight.sideslip_deg, hose.*, drogue.*).
SteadyStateParams SteadyStateParamsFromConfig(const Config& config);

/// Modal model parameters (hose.*, drogue.*, flight.*, atmosphere.*).
ModalModelParams ModalModelParamsFromConfig(const Config& config);

/// Reference model parameters (hose.*, drogue.*, flight.*, reference.*).
ReferenceModelParams ReferenceModelParamsFromConfig(const Config& config);

/// Re-linearisation rule (hose.relinearisation.*).
RelinearisationParams RelinearisationParamsFromConfig(const Config& config);

/// Everything a hose simulator is built from (every section but node.*, of which only rate_hz
/// enters, as the frame step). Loads the receiver's table once. Throws ConfigError or InputError.
HoseSimParams HoseSimParamsFromConfig(const Config& config);

/// The same with the receiver's table given (see FlowFieldParamsFromConfig): for a change of
/// parameters that keeps receiver.flow_table, so that nothing is read from disk again.
HoseSimParams HoseSimParamsFromConfig(const Config& config,
                                      std::shared_ptr<const ReceiverFlowTable> table);

}  // namespace aar
