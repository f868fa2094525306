// libFuzzer harness: arbitrary bytes as a tanker trajectory file. A rejection is an InputError
// (exit 2 in the programs); anything else escaping, a crash, a sanitizer report, a hang or an
// allocation beyond libFuzzer's -rss_limit_mb is a finding. An accepted table is evaluated inside
// its span and beyond its ends, where the pose must be finite.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/common/errors.hpp"
#include "core/config/trajectory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aar::TankerTrajectory tr = aar::ParseTrajectory(text, "fuzz.csv");
    for (const double t : {-1.0, 0.0, 0.37 * tr.span_s(), tr.span_s(), tr.span_s() + 1.0}) {
      const aar::TrajectoryPose p = aar::TrajectoryPoseAt(tr, t);
      if (!p.p_W.allFinite() || !p.a_W.allFinite() || !p.w_dot_W.allFinite()) std::abort();
    }
  } catch (const aar::InputError&) {
  }
  return 0;
}
