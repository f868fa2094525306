#pragma once
/// \file
/// How messages show numbers. Not real-time safe (allocates).

#include <sstream>
#include <string>

namespace aar {

/// `v` with up to 10 significant digits ("30", "0.0045", "1e+308", "nan").
inline std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace aar
