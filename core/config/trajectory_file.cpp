#include "core/config/trajectory_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <ostream>
#include <sstream>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/common/units.hpp"
#include "core/config/input_file.hpp"
#include "core/config/number_field.hpp"
#include "core/sim/flight_envelope.hpp"

namespace aar {
namespace {

/// Columns of a row, in file order [-].
constexpr std::size_t kColumns = 7;
/// Column names, as in the header.
constexpr std::array<const char*, kColumns> kColumnNames = {
    "time_s", "north_m", "east_m", "down_m", "roll_deg", "pitch_deg", "yaw_deg"};
/// Largest |north| and |east| [m] (as a scenario's start position).
constexpr double kMaxHorizontal_m = 1.0e6;
/// Largest |roll| [deg].
constexpr double kMaxRoll_deg = 180.0;
/// Largest |yaw| as written [deg] (unwrapped on load).
constexpr double kMaxYaw_deg = 360.0;

/// "origin:line: column: problem".
InputError Error(const std::string& origin, int line, const std::string& column,
                 const std::string& problem) {
  return InputError(origin + ":" + std::to_string(line) + ": " + column + ": " + problem);
}

/// The comma-separated fields of `raw`, blanks around each removed.
std::vector<std::string> Fields(const std::string& raw) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = raw.find(',', start);
    std::string f =
        raw.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = f.find_first_not_of(" \t");
    const std::size_t last = f.find_last_not_of(" \t");
    fields.push_back(first == std::string::npos ? "" : f.substr(first, last - first + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

/// True for a blank line or a comment.
bool Skipped(const std::string& raw) {
  const std::size_t first = raw.find_first_not_of(" \t");
  return first == std::string::npos || raw[first] == '#';
}

/// The header: exactly the column names, in order.
void CheckHeader(const std::vector<std::string>& fields, const std::string& origin, int line) {
  for (std::size_t c = 0; c < std::max(fields.size(), kColumns); ++c) {
    if (c >= kColumns) {
      throw Error(origin, line, "header",
                  "column " + std::to_string(c + 1) + " '" + fields[c] +
                      "': expected exactly the columns " + kTrajectoryHeader);
    }
    if (c >= fields.size() || fields[c] != kColumnNames[c]) {
      throw Error(origin, line, "header",
                  "column " + std::to_string(c + 1) + " is '" +
                      (c < fields.size() ? fields[c] : std::string()) + "', expected '" +
                      kColumnNames[c] + "' (the header is " + kTrajectoryHeader + ")");
    }
  }
}

/// A finite number from `token` in column `column`.
double Number(const std::string& token, const std::string& origin, int line, std::size_t column) {
  double value = 0.0;
  std::string why;
  if (!ParseFiniteNumber(token, value, why)) throw Error(origin, line, kColumnNames[column], why);
  return value;
}

/// Fails unless `value` of `column` is in [lo, hi] (`unit` for the message).
void CheckRange(double value, double lo, double hi, const char* unit, const std::string& origin,
                int line, std::size_t column) {
  if (!(value >= lo && value <= hi)) {
    throw Error(origin, line, kColumnNames[column],
                FormatNumber(value) + " " + unit + ": must be in [" + FormatNumber(lo) + ", " +
                    FormatNumber(hi) + "] " + unit);
  }
}

/// The spline's speed and load factor at every row (the flight envelope; the acceleration is
/// linear between rows, so the load factor's largest value is at a row).
void CheckKinematics(const TankerTrajectory& tr, const std::vector<int>& lines,
                     const std::string& origin) {
  TrajectoryRow y{}, dy{}, ddy{};
  for (std::size_t i = 0; i < tr.time_s.size(); ++i) {
    SampleTrajectory(tr, tr.time_s[i], y, dy, ddy);
    const Vec3 v(dy[kTrajectoryNorth], dy[kTrajectoryEast], dy[kTrajectoryDown]);
    const Vec3 a(ddy[kTrajectoryNorth], ddy[kTrajectoryEast], ddy[kTrajectoryDown]);
    const double speed = v.norm();
    if (!(speed >= kMinAirspeed_mps && speed <= kMaxAirspeed_mps)) {
      throw Error(origin, lines[i], "north_m,east_m,down_m",
                  "the path's speed here is " + FormatNumber(speed) + " m/s: must be in [" +
                      FormatNumber(kMinAirspeed_mps) + ", " + FormatNumber(kMaxAirspeed_mps) +
                      "] m/s (the airspeed, in still air)");
    }
    const double load = (a - kStandardGravity * Vec3::UnitZ()).norm() / kStandardGravity;
    if (!(load <= kMaxTrajectoryLoadFactor)) {
      throw Error(origin, lines[i], "north_m,east_m,down_m",
                  "the path's acceleration here (" + FormatNumber(a.x()) + ", " +
                      FormatNumber(a.y()) + ", " + FormatNumber(a.z()) +
                      ") m/s^2 is a load factor |a - g| / g of " + FormatNumber(load) +
                      ": must be <= " + FormatNumber(kMaxTrajectoryLoadFactor) +
                      " (noisy positions need smoothing before use)");
    }
    // the air data and rate the node would check in each sample a player sends
    const TrajectoryPose pose = TrajectoryPoseAt(tr, tr.time_s[i]);
    const Vec3 v_T = pose.q_WT.conjugate() * v;
    const double alpha_deg = std::atan2(v_T.z(), v_T.x()) * kRadToDeg;
    const double beta_deg = std::asin(v_T.y() / speed) * kRadToDeg;
    if (!(alpha_deg >= kMinTrajectoryAlpha_deg && alpha_deg <= kMaxTrajectoryAlpha_deg)) {
      throw Error(origin, lines[i], "roll_deg,pitch_deg,yaw_deg",
                  "the velocity's angle of attack here is " + FormatNumber(alpha_deg) +
                      " deg: must be in [" + FormatNumber(kMinTrajectoryAlpha_deg) + ", " +
                      FormatNumber(kMaxTrajectoryAlpha_deg) + "] deg (still air)");
    }
    if (!(std::abs(beta_deg) <= kMaxTrajectorySideslip_deg)) {
      throw Error(origin, lines[i], "roll_deg,pitch_deg,yaw_deg",
                  "the velocity's sideslip here is " + FormatNumber(beta_deg) +
                      " deg: must be within +-" + FormatNumber(kMaxTrajectorySideslip_deg) +
                      " deg (still air: the attitude must follow the path)");
    }
    const double rate = pose.w_W.norm();
    if (!(rate <= kMaxTrajectoryRate_radps)) {
      throw Error(origin, lines[i], "roll_deg,pitch_deg,yaw_deg",
                  "the attitude turns at " + FormatNumber(rate) + " rad/s here: must be <= " +
                      FormatNumber(kMaxTrajectoryRate_radps) + " rad/s");
    }
  }
}

}  // namespace

TankerTrajectory ParseTrajectory(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool header = false;
  TankerTrajectory tr;
  tr.source = origin;
  std::vector<int> lines;
  double t0 = 0.0;
  double previous_time = 0.0;
  double unwrap_rad = 0.0;  // multiple of 2 pi added to the yaw as written
  double previous_yaw_deg = 0.0;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    // a spreadsheet's UTF-8 byte-order mark before the first line
    if (line == 1 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0) raw.erase(0, 3);
    if (Skipped(raw)) continue;
    const std::vector<std::string> fields = Fields(raw);
    if (!header) {
      CheckHeader(fields, origin, line);
      header = true;
      continue;
    }
    if (fields.size() != kColumns) {
      throw Error(origin, line, fields.size() < kColumns ? kColumnNames[fields.size()] : "row",
                  "expected " + std::to_string(kColumns) + " values (" + kTrajectoryHeader +
                      "), got " + std::to_string(fields.size()));
    }
    if (tr.time_s.size() == kMaxTrajectoryRows) {
      throw Error(origin, line, "time_s",
                  "more than " + std::to_string(kMaxTrajectoryRows) + " rows");
    }
    std::array<double, kColumns> v{};
    for (std::size_t c = 0; c < kColumns; ++c) v[c] = Number(fields[c], origin, line, c);
    if (!tr.time_s.empty() && !(v[0] > previous_time)) {
      throw Error(origin, line, "time_s",
                  FormatNumber(v[0]) + " s: must be > the previous row's " +
                      FormatNumber(previous_time) + " s (times strictly increasing)");
    }
    CheckRange(v[1], -kMaxHorizontal_m, kMaxHorizontal_m, "m", origin, line, 1);
    CheckRange(v[2], -kMaxHorizontal_m, kMaxHorizontal_m, "m", origin, line, 2);
    CheckRange(v[3], -kMaxAltitude_m, -kMinAltitude_m, "m", origin, line, 3);
    CheckRange(v[4], -kMaxRoll_deg, kMaxRoll_deg, "deg", origin, line, 4);
    CheckRange(v[5], -kMaxTrajectoryPitch_deg, kMaxTrajectoryPitch_deg, "deg", origin, line, 5);
    CheckRange(v[6], -kMaxYaw_deg, kMaxYaw_deg, "deg", origin, line, 6);
    if (tr.time_s.empty()) {
      t0 = v[0];
    } else {
      // the shorter way round from the previous row's yaw: a heading that crosses 180 deg
      const double step = v[6] - previous_yaw_deg;
      unwrap_rad -= 2.0 * std::numbers::pi * std::round(step / 360.0);
    }
    previous_time = v[0];
    previous_yaw_deg = v[6];
    tr.time_s.push_back(v[0] - t0);
    tr.value.push_back(
        {v[1], v[2], v[3], v[4] * kDegToRad, v[5] * kDegToRad, v[6] * kDegToRad + unwrap_rad});
    lines.push_back(line);
  }
  if (!header)
    throw Error(origin, line + 1, "header", std::string("missing: expected ") + kTrajectoryHeader);
  if (tr.time_s.size() < kMinTrajectoryRows) {
    throw Error(origin, line + 1, "time_s",
                std::to_string(tr.time_s.size()) + " rows: a trajectory needs at least " +
                    std::to_string(kMinTrajectoryRows) + " (the cubic spline's not-a-knot ends)");
  }
  FitTrajectory(tr);
  CheckKinematics(tr, lines, origin);
  return tr;
}

TankerTrajectory LoadTrajectory(const std::string& path) {
  return ParseTrajectory(ReadInputFile(path, "trajectory file", kMaxTrajectoryFileBytes), path);
}

void WriteTrajectoryHeader(std::ostream& out) { out << kTrajectoryHeader << "\n"; }

void WriteTrajectoryRow(std::ostream& out, double t_s, const Vec3& p_W, const Quat& q_WT) {
  const Mat3 r = q_WT.normalized().toRotationMatrix();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  std::array<char, 256> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t_s,
                p_W.x(), p_W.y(), p_W.z(), roll * kRadToDeg, pitch * kRadToDeg, yaw * kRadToDeg);
  out << buffer.data();
}

}  // namespace aar
