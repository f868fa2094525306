#pragma once
/// \file
/// DDS-Security files for the tests: tools/make_security.sh run into a scratch folder (a test CA,
/// the identities host, node, ig and operator, the signed governance), and the --set options
/// that make a program use them.

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/run_command.hpp"

namespace aar::test {

/// Makes the security files in `dir` (created); returns false (and the script's stderr in
/// `error`) when the script failed.
inline bool MakeSecurityFiles(const std::filesystem::path& dir, std::string& error) {
  const CommandResult r = RunArgv({"sh", AAR_SOURCE_DIR "/tools/make_security.sh", dir.string()});
  error = r.err;
  return r.exit_code == 0;
}

/// The --set options (without "--set") that put a program on the security files in `dir`, with
/// `identity` ("" = the program's own).
inline std::vector<std::string> SecuritySettings(const std::filesystem::path& dir,
                                                 const std::string& identity = "") {
  std::vector<std::string> sets = {"node.security.enabled=true",
                                   "node.security.directory=" + dir.string()};
  if (!identity.empty()) sets.push_back("node.security.identity=" + identity);
  return sets;
}

}  // namespace aar::test
