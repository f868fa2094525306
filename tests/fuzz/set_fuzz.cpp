// libFuzzer harness: arbitrary bytes as --set options (one per line) over a short base
// configuration (every key it leaves out takes its default, so the options can reach every key
// through the same path as over a full file, at a small fraction of the parse per input). A
// rejection is a ConfigError or InputError (exit 2 in the programs); anything else escaping, a
// crash, a sanitizer report or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/config/config.hpp"

namespace {

/// Most --set options taken from one input [-].
constexpr std::size_t kMaxSets = 16;

/// The base configuration's text: one key of each kind the options override (a number, a
/// mapping, a list).
constexpr const char* kBaseText =
    "hose:\n  length_m: 25\n  modes: {lateral: 8}\nflight: {sideslip_deg: 2}\n"
    "node:\n  receiver_ids: [2, 3]\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> sets;
  for (std::string line; std::getline(in, line) && sets.size() < kMaxSets;) sets.push_back(line);
  try {
    (void)aar::LoadConfigFromString(kBaseText, "set_base.yaml", sets);
  } catch (const aar::ConfigError&) {
  } catch (const aar::InputError&) {
  }
  return 0;
}
