#pragma once
/// \file
/// Docking parameters from a validated configuration (the loading layer): the probe
/// (receiver.*) and the docking section (docking.*) become the physics-side Params of the
/// contact model, the latch and the hose reel. Not real-time safe (run at start-up).

#include "core/config/config.hpp"
#include "core/drogue/docking.hpp"
#include "core/hose/hose_reel.hpp"

namespace aar {

/// The probe of a receiver type (its probe_* keys; the axis normalised).
ProbeGeometry ProbeGeometryFromConfig(const ProbeConfig& probe);

/// Contact, latch and approach parameters (docking.*, receiver.probe_*): probe type 0 the
/// receiver section's, type i the probe of receiver.other_types[i - 1] for the receivers of its
/// ids (DockingParams::typed_receiver_ids). The Hunt-Crossley damping is solved from
/// docking.contact.restitution at docking.contact.restitution_speed_mps. Throws ConfigError if the
/// result fails its own check (a rule the schema does not cover).
DockingParams DockingParamsFromConfig(const Config& config);

/// The hose reel (docking.reel.*): full trail at hose.length_m, the take-up stop travel_m inside
/// it. Throws ConfigError as above.
HoseReelParams HoseReelParamsFromConfig(const Config& config);

}  // namespace aar
