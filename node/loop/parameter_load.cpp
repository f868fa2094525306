#include "node/loop/parameter_load.hpp"

#include <algorithm>

namespace aar::node {
namespace {

constexpr std::string_view kOrigin = "SimControl parameters";

// physics that may change in flight; each is a scalar of the schema (core/config/config.cpp)
constexpr std::array<std::string_view, 15> kInFlightKeys = {
    "atmosphere.temperature_offset_K",       // the air mass changes along the track
    "atmosphere.density_kg_per_m3",          //
    "hose.linear_density_kg_per_m",          // the hose dry or full of fuel
    "hose.tangential_friction_coefficient",  // the hose's skin friction (wet, iced)
    "hose.normal_drag_coefficient",          // its cross-flow drag
    "hose.reynolds_dependence",              //
    "drogue.drag_coefficient",               // the canopy's aerodynamics
    "drogue.lift_curve_slope_per_rad",       //
    "drogue.moment_curve_slope_per_rad",     //
    "tanker.mass_kg",                        // fuel given away: the wake's circulation
    "flow.tanker_wake.enabled",              // flow-field terms on and off
    "flow.tanker_wake.lift_coefficient",     // flaps and weight
    "flow.tanker_wake.descent_rate_mps",     //
    "flow.slipstream.enabled",               //
    "flow.receiver_bow_wave.enabled",        //
};

bool Blank(char c) noexcept { return c == ' ' || c == '\t'; }

std::string_view Trim(std::string_view s) noexcept {
  while (!s.empty() && Blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && Blank(s.back())) s.remove_suffix(1);
  return s;
}

bool ValueCharacter(char c) noexcept {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' ||
         c == '+' || c == '-' || c == '_';
}

}  // namespace

std::span<const std::string_view> InFlightParameterKeys() noexcept { return kInFlightKeys; }

const char* ParseParameterText(const char* text, std::size_t size, ParameterSet& out) noexcept {
  out.count = 0;
  if (text == nullptr) return "no parameter text";
  std::size_t length = 0;
  while (length < size && text[length] != '\0') ++length;
  if (length == size) return "the text is not NUL-terminated";
  std::string_view rest(text, length);
  while (true) {
    const std::size_t end = rest.find(';');
    const std::string_view item = Trim(rest.substr(0, end));
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      if (eq == std::string_view::npos) return "an item without '=' (expected dotted.key=value)";
      const std::string_view key = Trim(item.substr(0, eq));
      const std::string_view value = Trim(item.substr(eq + 1));
      if (key.empty()) return "an empty key";
      if (value.empty()) return "an empty value";
      if (std::find(kInFlightKeys.begin(), kInFlightKeys.end(), key) == kInFlightKeys.end()) {
        return "a key that may not change in flight (see docs/node.md for the list)";
      }
      if (!std::all_of(value.begin(), value.end(), ValueCharacter)) {
        return "a value that is not a plain number, switch or word";
      }
      for (std::size_t i = 0; i < out.count; ++i) {
        if (out.pairs[i].key == key) return "a key given twice";
      }
      if (out.count == kMaxParameterPairs) return "more key=value pairs than one command takes";
      out.pairs[out.count++] = ParameterPair{key, value};
    }
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  if (out.count == 0) return "no key=value given";
  return nullptr;
}

Config ApplyParameterText(const Config& config, const std::string& text) {
  ParameterSet set;
  if (const char* why = ParseParameterText(text.c_str(), text.size() + 1, set); why != nullptr) {
    throw ConfigError(std::string(kOrigin) + ": '" + text + "': " + why);
  }
  Config changed = config;
  for (std::size_t i = 0; i < set.count; ++i) {
    SetConfigValue(changed, std::string(set.pairs[i].key), std::string(set.pairs[i].value),
                   std::string(kOrigin));
  }
  return changed;
}

}  // namespace aar::node
