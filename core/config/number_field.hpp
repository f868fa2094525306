#pragma once
/// \file
/// One number field of a text input file (the receiver flow table, the tanker trajectory): the
/// whole field must spell a finite number. Not real-time safe (allocates the message).

#include <cmath>
#include <cstdlib>
#include <string>

namespace aar {

/// The finite number that the whole of `token` spells, in `value` (true); otherwise false, with
/// `why` "'<token>' is not a number" (empty, a partial or no number) or "non-finite value
/// '<token>'" (nan, inf, and overflow, which strtod gives as +-inf). Underflow to ~0 is accepted.
inline bool ParseFiniteNumber(const std::string& token, double& value, std::string& why) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') {
    why = "'" + token + "' is not a number";
    return false;
  }
  if (!std::isfinite(value)) {
    why = "non-finite value '" + token + "'";
    return false;
  }
  return true;
}

}  // namespace aar
