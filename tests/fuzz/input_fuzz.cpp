// libFuzzer harness: the node's input path from the wire on. An input is a sequence of records
// [topic byte][length, 2 bytes little-endian][CDR payload, encapsulation header first]: topic 0 an
// AircraftState, 1 a SimControl, 2 a FrameTick, each deserialised by the generated type support as
// a DataReader does, then handed on as the node's listeners do: AircraftState through
// FromAircraftState into an InputConditioner (tanker 1, receiver 2, the default limits), SimControl
// through FromSimControl and, for a parameter load, ParseParameterText and ApplyParameterText on
// the fixture configuration. Findings: a crash, a sanitizer report, an exception escaping, a hang,
// or an accepted aircraft state that is not finite, outside the limits or not a unit attitude.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/common/errors.hpp"
#include "core/config/config.hpp"
#include "node/dds/convert.hpp"
#include "node/input/aircraft_input.hpp"
#include "node/loop/parameter_load.hpp"

namespace {

using aar::node::AircraftRole;
using aar::node::AircraftSample;
using aar::node::InputConditioner;
using aar::node::InputLimits;
using aar::node::TrackedAircraft;

/// Time between two records as the node would receive them [ns] (a 500 Hz host).
constexpr std::int64_t kRecordSpacing_ns = 2'000'000;
/// Tolerance on an accepted attitude's norm after normalisation [-].
constexpr double kUnitTolerance = 1e-12;

/// The fixture configuration, loaded once.
const aar::Config& FixtureConfig() {
  static const aar::Config config = aar::LoadConfig(AAR_FUZZ_CONFIG);
  return config;
}

/// Deserialises `size` bytes as the type support `Support` does for a DataReader. The generated
/// code throws on some malformed payloads (an unknown encapsulation kind); the node's listeners
/// count and skip such a sample (node/dds/node_io.cpp), and so does this.
template <class Support, class Sample>
bool Deserialise(const std::uint8_t* data, std::size_t size, Sample& sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  Support support;
  try {
    return support.deserialize(&payload, &sample);
  } catch (const std::exception&) {
    return false;
  }
}

/// Aborts unless the accepted sample is finite, inside the limits and of unit attitude.
void CheckAccepted(const AircraftSample& s, const InputLimits& limits) {
  const bool finite = s.p_WB.allFinite() && s.v_WB.allFinite() && s.a_WB.allFinite() &&
                      s.q_WB.coeffs().allFinite() && s.w_WB_B.allFinite() &&
                      std::isfinite(s.true_airspeed_mps) && std::isfinite(s.alpha_rad) &&
                      std::isfinite(s.beta_rad) && std::isfinite(s.pressure_altitude_m) &&
                      std::isfinite(s.sim_time_s);
  if (!finite) std::abort();
  if (s.p_WB.cwiseAbs().maxCoeff() > limits.max_abs_position_m) std::abort();
  if (s.v_WB.norm() > limits.max_speed_mps) std::abort();
  if (s.true_airspeed_mps < limits.min_true_airspeed_mps ||
      s.true_airspeed_mps > limits.max_true_airspeed_mps) {
    std::abort();
  }
  if (std::abs(s.q_WB.norm() - 1.0) > kUnitTolerance) std::abort();
}

void OfferAircraft(const std::uint8_t* data, std::size_t size, InputConditioner& conditioner,
                   const InputLimits& limits, std::int64_t now_ns) {
  ::aar::AircraftState state;
  if (!Deserialise<::aar::AircraftStatePubSubType>(data, size, state)) return;
  const AircraftSample s = aar::node::FromAircraftState(state, now_ns, now_ns);
  if (conditioner.Offer(s)) {
    const AircraftSample* latest = conditioner.Latest(s.id);
    if (latest == nullptr) std::abort();  // accepted but not kept
    CheckAccepted(*latest, limits);
  }
}

void OfferControl(const std::uint8_t* data, std::size_t size) {
  ::aar::SimControl control;
  if (!Deserialise<::aar::SimControlPubSubType>(data, size, control)) return;
  aar::node::ControlRecord record;
  if (!aar::node::FromSimControl(control, record)) return;
  if (record.command != aar::node::ControlCommand::kLoadParameters) return;
  aar::node::ParameterSet set;
  if (aar::node::ParseParameterText(record.parameters.data(), record.parameters.size(), set) !=
      nullptr) {
    return;
  }
  try {
    (void)aar::node::ApplyParameterText(FixtureConfig(), record.parameters.data());
  } catch (const aar::ConfigError&) {
  }
}

void OfferTick(const std::uint8_t* data, std::size_t size) {
  ::aar::FrameTick tick;
  (void)Deserialise<::aar::FrameTickPubSubType>(data, size, tick);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const InputLimits limits;
  const std::array<TrackedAircraft, 2> tracked = {TrackedAircraft{1, AircraftRole::kTanker},
                                                  TrackedAircraft{2, AircraftRole::kReceiver}};
  InputConditioner conditioner(tracked, limits);
  std::int64_t now_ns = kRecordSpacing_ns;
  std::size_t at = 0;
  while (at + 3 <= size) {
    const std::uint8_t topic = data[at];
    const std::size_t claimed = data[at + 1] | (static_cast<std::size_t>(data[at + 2]) << 8);
    const std::size_t length = std::min(claimed, size - at - 3);
    const std::uint8_t* payload = data + at + 3;
    switch (topic % 3) {
      case 0:
        OfferAircraft(payload, length, conditioner, limits, now_ns);
        break;
      case 1:
        OfferControl(payload, length);
        break;
      default:
        OfferTick(payload, length);
        break;
    }
    at += 3 + length;
    now_ns += kRecordSpacing_ns;
  }
  return 0;
}
