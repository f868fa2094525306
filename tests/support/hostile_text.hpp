#pragma once
/// \file
/// Hostile text for the plot tests: each string would run `touch MARKER` if a program spliced it
/// into a gnuplot script or a shell command line (quotes closing a string, gnuplot's system(),
/// a newline followed by gnuplot's `!` shell escape, backticks, $(...)). A test passes it as a
/// title, a description or a path and then checks that MARKER was never created.

#include <filesystem>
#include <string>
#include <vector>

namespace aar::test {

/// Texts without control characters: the programs must use them verbatim (or refuse them) and
/// run nothing. `marker` is the absolute path of the file a command would create.
inline std::vector<std::string> HostileTexts(const std::filesystem::path& marker) {
  const std::string m = marker.string();
  return {
      "x'; system('touch " + m + "'); print '",
      "x\"; system(\"touch " + m + "\"); print \"",
      "x'.system('touch " + m + "').'",
      "`touch " + m + "`",
      "$(touch " + m + ")",
      "x'\\'; `touch " + m + "`; #",
  };
}

/// Texts with a control character: every plotting command must refuse them with exit code 2.
inline std::vector<std::string> ControlTexts(const std::filesystem::path& marker) {
  const std::string m = marker.string();
  return {
      "x\n!touch " + m + "\n#",
      "x\r!touch " + m,
      "x'\n system('touch " + m + "')\n",
  };
}

}  // namespace aar::test
