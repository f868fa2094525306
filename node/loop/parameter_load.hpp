#pragma once
/// \file
/// The operator's parameter command (CMD_LOAD_PARAMETERS, "key=value;key=value"): parsed into
/// dotted keys first, every key checked against the short list of physics parameters that may
/// change in flight (docs/node.md), and only then applied to a copy of the running
/// configuration key by key through the schema (SetConfigValue: the same type, range and unit
/// rules as a file; no YAML text of the whole configuration). The mapping form ("hose={...}"),
/// any key off the list, every path-valued key and any value that is not a plain number, switch
/// or word are refused. ParseParameterText is real-time safe, so the loop refuses a bad command
/// at once; ApplyParameterText is the worker's.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "core/config/config.hpp"

namespace aar::node {

/// Largest number of key=value pairs in one command [-].
inline constexpr std::size_t kMaxParameterPairs = 8;

/// One key=value of a command (views into the command's text).
struct ParameterPair {
  std::string_view key;    ///< dotted configuration key
  std::string_view value;  ///< its value in the key's file unit
};

/// A parsed command.
struct ParameterSet {
  std::array<ParameterPair, kMaxParameterPairs> pairs{};  ///< pairs in the order given
  std::size_t count = 0;                                  ///< pairs in use [-]
};

/// The dotted keys an operator command may set while the node runs: physics parameters that
/// change in flight (fuel in the hose, the drogue's and the hose's aerodynamics, the air, the
/// tanker's weight and lift). Nothing that sizes the model, names a file, or is the node's own.
std::span<const std::string_view> InFlightParameterKeys() noexcept;

/// Parses `text` (a NUL-terminated command of at most `size` bytes) into `out`. Returns nullptr
/// when the command is acceptable, otherwise a fixed sentence saying why not (no key=value, no
/// '=', an empty key, a key off the list, a repeated key, a value with characters other than
/// letters, digits, '.', '+', '-' and '_', more than kMaxParameterPairs pairs, no NUL). Items are
/// separated by ';' and trimmed of blanks. Real-time safe.
const char* ParseParameterText(const char* text, std::size_t size, ParameterSet& out) noexcept;

/// `config` with the command `text` applied: parsed and checked as ParseParameterText does, then
/// each key set by SetConfigValue and the whole validated. Throws ConfigError naming the key,
/// the value and its unit ("SimControl parameters: ..."). Not real-time safe.
Config ApplyParameterText(const Config& config, const std::string& text);

}  // namespace aar::node
