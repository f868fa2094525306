#pragma once
/// \file
/// Publishes the aircraft states of a scenario over DDS (aar_player, and the demo of aar_node):
/// at frame k the tanker's and (when present) the receiver's AircraftState at
/// t_k = start + k / rate, from ScenarioInputsAt(), so that a node fed at exactly the frame times
/// sees the inputs of the offline run. In lock-step mode it follows each frame's states with a
/// FrameTick and waits (bounded) for the HoseState computed from them before the next frame.
/// Not real-time safe (it writes to DDS); it paces itself on CLOCK_MONOTONIC.

#include <atomic>
#include <cstdint>

#include "core/config/config.hpp"
#include "core/sim/scenario.hpp"
#include "node/dds/participant.hpp"

namespace aar::node {

/// How to play a scenario.
struct PlayerOptions {
  double rate_hz = 100.0;             ///< frames per second of scenario time [Hz]
  bool lockstep = false;              ///< publish FrameTick and wait for each frame's HoseState
  double duration_s = 0.0;            ///< scenario time to play; 0 = the scenario's duration [s]
  double start_s = 0.0;               ///< scenario time of the first frame [s]
  double ack_timeout_s = 2.0;         ///< lock-step: longest wait for a frame's HoseState [s]
  double discovery_timeout_s = 10.0;  ///< longest wait for the node's readers [s]
  bool realtime_pacing = true;  ///< free mode: one frame per 1/rate of wall time (else flat out)
  /// Lock-step: also keep each frame to its slot of wall time, as a host running in real time
  /// does (else the next frame follows the node's answer at once).
  bool lockstep_pacing = false;
};

/// What a run did.
struct PlayerReport {
  std::uint64_t frames = 0;        ///< frames published [-]
  std::uint64_t ack_timeouts = 0;  ///< lock-step frames whose HoseState did not come in time [-]
  bool matched = false;            ///< a node's reader was discovered before the first frame
};

/// Plays one scenario on `participant`.
class ScenarioPlayer {
 public:
  /// Creates the writers (and, in lock-step, the HoseState reader). Throws std::runtime_error.
  ScenarioPlayer(Participant& participant, const Config& config, const Scenario& scenario,
                 const PlayerOptions& options);
  ~ScenarioPlayer();
  ScenarioPlayer(const ScenarioPlayer&) = delete;
  ScenarioPlayer& operator=(const ScenarioPlayer&) = delete;

  /// Plays until the end or until `stop` becomes true.
  PlayerReport Run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace aar::node
