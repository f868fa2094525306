#pragma once
/// \file
/// The one way the tools run gnuplot. The script is the program's own text only; everything that
/// comes from a user (titles, scenario descriptions, output and data paths) reaches gnuplot as
/// the string variables ARG1..ARG9 of `gnuplot -c SCRIPT ARG...`, which gnuplot takes verbatim and
/// never parses as commands. gnuplot is started by posix_spawnp with an argument vector (no
/// shell); the script goes through a private temporary file made by mkstemp. Text with a control
/// character (a newline, a carriage return, ...) is refused before anything runs. Not real-time
/// safe.

#include <string>
#include <vector>

namespace aar::cli {

/// One user-supplied string handed to gnuplot as ARGn.
struct GnuplotArgument {
  std::string what;   ///< what it is, for the error message ("--out", "scenario description")
  std::string value;  ///< the text itself
};

/// Most arguments gnuplot 5 passes to a script (ARG1..ARG9) [-].
inline constexpr std::size_t kMaxGnuplotArguments = 9;

/// Throws aar::InputError "`what` ...: contains a control character (byte 0xNN at offset K)"
/// when `text` holds a byte below 0x20 or 0x7f.
void RefuseControlCharacters(const std::string& what, const std::string& text);

/// Runs gnuplot on `script` with `arguments` as ARG1..ARGn. Throws aar::InputError for an
/// argument with a control character (or more than kMaxGnuplotArguments of them), and
/// std::runtime_error when gnuplot cannot be started or exits non-zero. gnuplot's own output
/// goes to stderr.
void RunGnuplot(const std::string& script, const std::vector<GnuplotArgument>& arguments);

/// Runs `argv` (argv[0] looked up in PATH; no shell) with stdin from /dev/null and stdout into
/// `stdout_fd`, stderr inherited; waits and returns its exit status (128 + signal when killed,
/// -1 when it could not be started).
int RunProgram(const std::vector<std::string>& argv, int stdout_fd);

}  // namespace aar::cli
