// libFuzzer harness: arbitrary bytes as a scenario file's text. A rejection is an InputError
// (exit 2 in the programs); anything else escaping, a crash, a sanitizer report or a hang is a
// finding. An accepted scenario is also evaluated over its run, which must stay finite.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/common/errors.hpp"
#include "core/config/input_file.hpp"
#include "core/config/scenario_file.hpp"

namespace {

/// Instants of the run sampled per accepted scenario [-].
constexpr int kSamples = 16;

bool Finite(const aar::Vec3& v) { return v.allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > aar::kMaxYamlFileBytes) return -1;  // the file loader refuses it before parsing
  const std::string text(reinterpret_cast<const char*>(data), size);
  aar::Scenario sc;
  try {
    sc = aar::LoadScenarioFromString(text, "fuzz.yaml");
  } catch (const aar::InputError&) {
    return 0;
  } catch (const aar::ConfigError&) {
    return 0;
  }
  const aar::ScenarioGeometry geometry;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = sc.duration_s * k / kSamples;
    const aar::SimInputs in = aar::ScenarioInputsAt(sc, geometry, t);
    if (!Finite(in.tanker.p_WB) || !Finite(in.tanker.v_WB) || !Finite(in.tanker.a_WB) ||
        !std::isfinite(in.tanker.true_airspeed_mps)) {
      std::abort();  // an accepted scenario flew a non-finite state
    }
  }
  return 0;
}
