#pragma once
/// \file
/// The one place where DDS samples (idl/aar.idl, DESIGN.md §6) and the project's own types meet.
/// Every function copies field by field with no allocation and no exception, so those used on
/// the loop or a DDS thread are real-time safe. Enumerations are mapped by name, never by cast.

#include <cstdint>

#include "aar/idl/aar.h"
#include "core/sim/sim_io.hpp"
#include "node/input/aircraft_input.hpp"
#include "node/loop/records.hpp"

namespace aar::node {

/// A received AircraftState as a sample for InputConditioner, stamped with the writer's source
/// time [ns since epoch] and the local reception time [ns, CLOCK_MONOTONIC]. Real-time safe.
AircraftSample FromAircraftState(const ::aar::AircraftState& in, std::int64_t source_time_ns,
                                 std::int64_t received_ns) noexcept;

/// The AircraftState that carries `in` (stamps are not part of the sample). Real-time safe.
void ToAircraftState(const AircraftSample& in, ::aar::AircraftState& out) noexcept;

/// A HoseState of hose `hose_id` from a loop record. Real-time safe.
void ToHoseState(const HoseStateRecord& in, std::uint32_t hose_id, ::aar::HoseState& out) noexcept;

/// The record a HoseState was made from (p_AD, not carried by the topic, is left zero).
HoseStateRecord FromHoseState(const ::aar::HoseState& in) noexcept;

/// The HoseModel of hose `hose_id` from the simulator's description; `p_DC_D` is the basket
/// centroid from the coupling point in D [m].
void ToHoseModel(const HoseDescriptionData& in, std::uint32_t hose_id, const Vec3& p_DC_D,
                 ::aar::HoseModel& out) noexcept;

/// The description a HoseModel carries (the binormal direction shares beta_bending).
HoseDescriptionData FromHoseModel(const ::aar::HoseModel& in) noexcept;

/// A NodeHealth of node `node_id` from a loop record. Real-time safe.
void ToNodeHealth(const HealthRecord& in, std::uint32_t node_id, ::aar::NodeHealth& out) noexcept;

/// The record a NodeHealth was made from.
HealthRecord FromNodeHealth(const ::aar::NodeHealth& in) noexcept;

/// A CouplingEvent of hose `hose_id` from a loop record. Real-time safe.
void ToCouplingEvent(const EventRecord& in, std::uint32_t hose_id,
                     ::aar::CouplingEvent& out) noexcept;

/// The record a CouplingEvent was made from.
EventRecord FromCouplingEvent(const ::aar::CouplingEvent& in) noexcept;

/// The loop's record of a SimControl; false for a command the node does not know. A parameter
/// text without its NUL is cut to fit. Real-time safe.
bool FromSimControl(const ::aar::SimControl& in, ControlRecord& out) noexcept;

/// The SimControl of hose `hose_id` that carries `in`.
void ToSimControl(const ControlRecord& in, std::uint32_t hose_id, ::aar::SimControl& out) noexcept;

}  // namespace aar::node
