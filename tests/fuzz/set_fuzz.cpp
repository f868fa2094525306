// libFuzzer harness: arbitrary bytes as --set options (one per line) over the fixture
// configuration. A rejection is a ConfigError or InputError (exit 2 in the programs); anything
// else escaping, a crash, a sanitizer report or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/config/config.hpp"
#include "core/config/input_file.hpp"

namespace {

/// Most --set options taken from one input [-].
constexpr std::size_t kMaxSets = 16;

/// The fixture configuration's text, read once.
const std::string& FixtureText() {
  static const std::string text =
      aar::ReadInputFile(AAR_FUZZ_CONFIG, "configuration file", aar::kMaxYamlFileBytes);
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> sets;
  for (std::string line; std::getline(in, line) && sets.size() < kMaxSets;) sets.push_back(line);
  try {
    (void)aar::LoadConfigFromString(FixtureText(), AAR_FUZZ_CONFIG, sets);
  } catch (const aar::ConfigError&) {
  } catch (const aar::InputError&) {
  }
  return 0;
}
