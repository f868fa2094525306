// libFuzzer harness: arbitrary bytes as a receiver flow-table file. A rejection is an InputError
// (exit 2 in the programs); anything else escaping, a crash, a sanitizer report, a hang or an
// allocation beyond libFuzzer's -rss_limit_mb is a finding. An accepted table is interpolated at
// one point, which must be finite.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/common/errors.hpp"
#include "core/config/receiver_table_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aar::ReceiverFlowTable table = aar::ParseReceiverFlowTable(text, "fuzz.aarflow");
    const aar::ReceiverFlowTableData& d = table.data();
    const aar::Vec3 u = table.Increment_R(d.box_min_R + 0.5 * d.spacing_R, d.airspeeds.front(),
                                          d.alphas.front(), d.betas.front());
    if (!u.allFinite()) std::abort();  // an accepted table interpolated to a non-finite value
  } catch (const aar::InputError&) {
  }
  return 0;
}
