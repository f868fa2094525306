// libFuzzer harness: arbitrary bytes as a configuration file's text. A rejection is a ConfigError
// or InputError (exit 2 in the programs); anything else escaping, a crash, a sanitizer report or
// a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/errors.hpp"
#include "core/config/config.hpp"
#include "core/config/input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > aar::kMaxYamlFileBytes) return -1;  // the file loader refuses it before parsing
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aar::LoadConfigFromString(text, "fuzz.yaml");
  } catch (const aar::ConfigError&) {
  } catch (const aar::InputError&) {
  }
  return 0;
}
