#pragma once
/// \file
/// What the real-time loop hands to the publisher thread (through SpscRing, by copy): plain
/// values of fixed size in the core's types and SI units. node/dds/convert.hpp turns them into
/// the DDS samples of DESIGN.md §6 on the publisher thread, so the loop never touches DDS.

#include <array>
#include <cstdint>

#include "core/config/config.hpp"
#include "core/sim/sim_io.hpp"
#include "node/input/aircraft_input.hpp"

namespace aar::node {

/// What the node is doing with its inputs (aar::ModelStatus of the IDL, same order).
enum class NodeStatus : int {
  kRunning = 0,  ///< inputs fresh, stepping
  kHold,         ///< tanker input stale: stepping with the inputs held at their last value
  kFrozen,       ///< stale longer than node.freeze_after_s: hose frozen
  kFault,        ///< the simulator rejected the step (non-finite, out of range, solver)
  kWaiting,      ///< no tanker sample received yet: not stepping
};

/// Name of a status ("running", "hold", "frozen", "fault", "waiting").
const char* NodeStatusName(NodeStatus status) noexcept;

/// Which input sample an output was computed from (DESIGN.md §6: for latency measurement).
struct InputStamp {
  std::uint64_t sequence = 0;       ///< AircraftState.sequence_number [-]
  double sim_time_s = 0.0;          ///< its sim_time_s [s]
  std::int64_t source_time_ns = 0;  ///< its DDS source timestamp [ns since epoch]
};

/// One HoseState to publish.
struct HoseStateRecord {
  std::uint64_t frame = 0;                   ///< node frame number (1 = first step) [-]
  SimOutputs outputs;                        ///< the simulator's outputs after the step
  NodeStatus status = NodeStatus::kRunning;  ///< input state of the frame [-]
  InputStamp tanker;                         ///< the tanker sample used
  std::uint32_t receiver_id = 0;             ///< receiver used (0 = none) [-]
  InputStamp receiver;                       ///< its sample
  std::int64_t step_done_time_ns = 0;        ///< wall clock when the step ended [ns since epoch]
};

/// What became of an operator's command (aar::CommandResult, same order).
enum class CommandResult : int {
  kNone = 0,  ///< no command yet
  kPending,   ///< queued: a parameter load still being built
  kAccepted,  ///< carried out (a parameter load: swapped in)
  kRejected,  ///< refused
};

/// The loop's statistics over one health interval (aar::NodeHealth).
struct HealthRecord {
  double sim_time_s = 0.0;             ///< simulation time at the report [s]
  std::uint64_t frames = 0;            ///< frames stepped since start [-]
  double period_mean_s = 0.0;          ///< mean wake-to-wake period over the interval [s]
  double period_max_s = 0.0;           ///< its maximum [s]
  double compute_p50_us = 0.0;         ///< step compute time percentiles [us]
  double compute_p99_us = 0.0;         ///< [us]
  double compute_max_us = 0.0;         ///< [us]
  double wakeup_latency_p50_us = 0.0;  ///< wake-up after the deadline [us]
  double wakeup_latency_p99_us = 0.0;  ///< [us]
  double wakeup_latency_max_us = 0.0;  ///< [us]
  std::uint64_t overruns = 0;          ///< frames whose work ran past the next deadline [-]
  std::uint64_t skipped_slots = 0;     ///< slots skipped to catch up [-]
  std::uint64_t samples_accepted = 0;  ///< input samples accepted since start [-]
  std::array<std::uint64_t, kRejectReasonCount> rejected_by_reason{};  ///< by RejectReason [-]
  double tanker_input_age_s = 0.0;  ///< age of the newest tanker sample (-1: none) [s]
  int n_receivers = 0;              ///< receivers tracked [-]
  std::array<std::uint32_t, kMaxNodeReceivers> receiver_ids{};   ///< their ids [-]
  std::array<double, kMaxNodeReceivers> receiver_input_age_s{};  ///< ages (-1: none) [s]
  NodeStatus status = NodeStatus::kWaiting;                      ///< input state now [-]
  std::uint64_t hose_states_dropped = 0;  ///< outputs lost because the ring was full [-]
  /// Frames whose own work (wake-up to done) took longer than a period [-]; the other overruns
  /// woke up late (the machine did not run the loop in time).
  std::uint64_t work_overruns = 0;
  /// Frames during whose work the loop thread blocked (voluntary context switches) [-]: 0 in a
  /// healthy node, whatever the machine's timing.
  std::uint64_t blocked_frames = 0;
  std::uint64_t commands_accepted = 0;  ///< SimControl commands carried out or queued [-]
  std::uint64_t commands_rejected = 0;  ///< SimControl commands refused [-]
  /// SimControl.sequence_number of the newest command (0: none) [-]
  std::uint64_t last_command_sequence = 0;
  CommandResult last_command_result = CommandResult::kNone;  ///< what became of it [-]
  /// Samples on a tracked id from a writer other than the followed one [-].
  std::uint64_t second_writer_samples = 0;
  std::uint64_t host_restarts = 0;     ///< host restarts accepted [-]
  std::uint64_t fault_recoveries = 0;  ///< automatic resets after a lasting fault [-]
};

/// An operator's command (aar::SimCommand, same order).
enum class ControlCommand : int {
  kReset = 0,         ///< back to the steady state
  kFreeze,            ///< hold the hose where it is
  kRun,               ///< resume
  kSetHoseExtension,  ///< reel the hose to a length
  kLoadParameters,    ///< load "key=value;key=value" parameters
};

/// Capacity of a command's parameter text, NUL included (aar::SimControl.parameter_set) [-].
inline constexpr std::size_t kParameterSetSize = 128;

/// One SimControl sample for the loop.
struct ControlRecord {
  std::uint64_t sequence = 0;                        ///< SimControl.sequence_number [-]
  ControlCommand command = ControlCommand::kRun;     ///< what to do [-]
  double hose_length_m = 0.0;                        ///< kSetHoseExtension target [m]
  std::array<char, kParameterSetSize> parameters{};  ///< kLoadParameters text, NUL-terminated [-]
};

/// Kind of a coupling event (aar::CouplingEventKind, same order).
enum class CouplingEventKind : int {
  kContact = 0,      ///< probe touched the canopy or rim
  kCapture,          ///< probe captured: coupled
  kDisconnect,       ///< normal disconnect
  kBreakaway,        ///< pulled out beyond the breakaway threshold
  kHoseWhipWarning,  ///< slack beyond the reel's take-up
};

/// One CouplingEvent to publish.
struct EventRecord {
  std::uint64_t event_sequence = 0;                      ///< increases per event [-]
  double sim_time_s = 0.0;                               ///< [s]
  CouplingEventKind kind = CouplingEventKind::kContact;  ///< what happened [-]
  std::uint32_t receiver_id = 0;                         ///< receiver involved [-]
  double closure_speed_mps = 0.0;  ///< probe speed toward the basket along its axis [m/s]
  Vec3 p_WD = Vec3::Zero();        ///< basket coupling point in W [m]
  double force_N = 0.0;            ///< contact or pull-out force [N] (0: not modelled)
};

}  // namespace aar::node
