#include "core/flow/receiver_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>

#include "core/app/program.hpp"
#include "core/common/units.hpp"

namespace aar {
namespace {

/// Largest grid accepted (nodes per case) [-].
constexpr std::size_t kMaxNodes = 10'000'000;
/// Largest number of flight conditions accepted [-].
constexpr std::size_t kMaxCases = 10'000;
/// Relative tolerance between a case line and the axis values (printing round-off) [-].
constexpr double kCaseMatchTolerance = 1e-9;

/// Locates `value` on a strictly increasing axis: lower index and fraction in [0, 1];
/// clamped at the ends; a single-value axis gives (0, 0).
void LocateOnAxis(const std::vector<double>& axis, double value, std::size_t& i0,
                  double& t) noexcept {
  const std::size_t n = axis.size();
  if (n == 1 || !(value > axis.front())) {
    i0 = 0;
    t = 0.0;
    return;
  }
  if (value >= axis.back()) {
    i0 = n - 2;
    t = 1.0;
    return;
  }
  const auto it = std::upper_bound(axis.begin(), axis.end(), value);
  i0 = static_cast<std::size_t>(it - axis.begin()) - 1;
  t = (value - axis[i0]) / (axis[i0 + 1] - axis[i0]);
}

/// One meaningful line of a table file, split into fields.
struct Line {
  int number = 0;                   // 1-based line number in the file
  std::vector<std::string> fields;  // blank-separated fields
};

/// Reads a table file line by line, skipping comments and blank lines, and builds messages.
class Reader {
 public:
  Reader(const std::string& text, std::string origin) : in_(text), origin_(std::move(origin)) {}

  /// Next meaningful line; false at end of file.
  bool Next(Line& line) {
    std::string raw;
    while (std::getline(in_, raw)) {
      ++number_;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      std::istringstream fields(raw);
      line.fields.clear();
      std::string f;
      while (fields >> f) line.fields.push_back(f);
      if (line.fields.empty() || line.fields.front().front() == '#') continue;
      line.number = number_;
      return true;
    }
    return false;
  }

  /// An InputError "origin:line: field: problem".
  [[nodiscard]] InputError Error(int line, const std::string& field,
                                 const std::string& problem) const {
    return InputError(origin_ + ":" + std::to_string(line) + ": " + field + ": " + problem);
  }

  /// Line number for an error at end of file.
  [[nodiscard]] int end_line() const { return number_ + 1; }

  /// Next line that must be there (else: truncated, expecting `what`).
  Line Require(const std::string& what) {
    Line line;
    if (!Next(line)) throw Error(end_line(), what, "truncated: end of file, expected " + what);
    return line;
  }

  /// A finite number from field `token` of keyword `field` on `line`.
  [[nodiscard]] double Number(const Line& line, const std::string& field,
                              const std::string& token) const {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      throw Error(line.number, field, "'" + token + "' is not a number");
    }
    // nan, inf and overflow (strtod gives +-HUGE_VAL = inf); underflow to ~0 is accepted
    if (!std::isfinite(value)) {
      throw Error(line.number, field, "non-finite value '" + token + "'");
    }
    return value;
  }

  /// A line `keyword v1 ... vn` with exactly n numbers.
  std::vector<double> Numbers(const std::string& keyword, std::size_t n) {
    const Line line = Require(keyword);
    if (line.fields.front() != keyword) {
      throw Error(line.number, keyword,
                  "expected keyword '" + keyword + "', got '" + line.fields.front() + "'");
    }
    if (line.fields.size() != n + 1) {
      throw Error(line.number, keyword,
                  "expected " + std::to_string(n) + " values, got " +
                      std::to_string(line.fields.size() - 1));
    }
    std::vector<double> values;
    for (std::size_t i = 1; i <= n; ++i) values.push_back(Number(line, keyword, line.fields[i]));
    return values;
  }

  /// A line `keyword count v1 ... vcount` (an axis), values strictly increasing in [lo, hi].
  std::vector<double> Axis(const std::string& keyword, double lo, double hi, bool open_lo) {
    const Line line = Require(keyword);
    if (line.fields.front() != keyword) {
      throw Error(line.number, keyword,
                  "expected keyword '" + keyword + "', got '" + line.fields.front() + "'");
    }
    if (line.fields.size() < 2) throw Error(line.number, keyword, "missing count");
    const double count = Number(line, keyword, line.fields[1]);
    if (count < 1.0 || count > static_cast<double>(kMaxCases) || count != std::floor(count)) {
      throw Error(line.number, keyword, "count must be an integer >= 1, got " + line.fields[1]);
    }
    const auto n = static_cast<std::size_t>(count);
    if (line.fields.size() != n + 2) {
      throw Error(line.number, keyword,
                  "count " + line.fields[1] + " does not match the " +
                      std::to_string(line.fields.size() - 2) + " values listed");
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = Number(line, keyword, line.fields[i + 2]);
      if ((open_lo ? v <= lo : v < lo) || v >= hi) {
        std::ostringstream range;
        range << "value " << line.fields[i + 2] << " outside " << (open_lo ? "(" : "[") << lo
              << ", " << hi << ")";
        throw Error(line.number, keyword, range.str());
      }
      if (!values.empty() && v <= values.back()) {
        throw Error(line.number, keyword, "values must be strictly increasing");
      }
      values.push_back(v);
    }
    return values;
  }

 private:
  std::istringstream in_;
  std::string origin_;
  int number_ = 0;
};

/// "node (i, j, k) at R = (x, y, z) m" for node index `node` of a case of `data`.
std::string NodeName(const ReceiverFlowTableData& data, std::size_t node) {
  const auto nx = static_cast<std::size_t>(data.points[0]);
  const auto ny = static_cast<std::size_t>(data.points[1]);
  const std::size_t i = node % nx;
  const std::size_t j = (node / nx) % ny;
  const std::size_t k = node / (nx * ny);
  const Vec3 p = data.box_min_R + Vec3(static_cast<double>(i) * data.spacing_R.x(),
                                       static_cast<double>(j) * data.spacing_R.y(),
                                       static_cast<double>(k) * data.spacing_R.z());
  std::ostringstream s;
  s << "node (" << i << ", " << j << ", " << k << ") at R = (" << p.x() << ", " << p.y() << ", "
    << p.z() << ") m";
  return s.str();
}

/// "|increment| X m/s exceeds 2 V_max = B m/s".
std::string ExcessText(double magnitude, double bound) {
  std::ostringstream s;
  s << std::setprecision(4) << "|increment| " << magnitude << " m/s exceeds "
    << kMaxIncrementPerAirspeed << " V_max = " << bound
    << " m/s (a potential-flow increment is bounded by the free stream)";
  return s.str();
}

/// True if a and b agree to the relative case-match tolerance.
bool SameValue(double a, double b) {
  return std::abs(a - b) <= kCaseMatchTolerance * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

}  // namespace

double IncrementBound(const ReceiverFlowTableData& data) noexcept {
  return data.airspeeds.empty() ? 0.0 : kMaxIncrementPerAirspeed * data.airspeeds.back();
}

std::string FindUnboundedIncrement(const ReceiverFlowTableData& data) {
  const double bound = IncrementBound(data);
  const std::size_t nodes = static_cast<std::size_t>(data.points[0]) *
                            static_cast<std::size_t>(data.points[1]) *
                            static_cast<std::size_t>(data.points[2]);
  const std::size_t n_alpha = data.alphas.size();
  const std::size_t n_beta = data.betas.size();
  if (nodes == 0 || n_alpha == 0 || n_beta == 0) return "";
  for (std::size_t n = 0; n < data.increments_R.size(); ++n) {
    const double magnitude = data.increments_R[n].norm();
    if (!(magnitude > bound)) continue;
    const std::size_t c = n / nodes;
    std::ostringstream s;
    s << "case V " << data.airspeeds[std::min(c / (n_alpha * n_beta), data.airspeeds.size() - 1)]
      << " m/s, alpha " << data.alphas[(c / n_beta) % n_alpha] * kRadToDeg << " deg, beta "
      << data.betas[c % n_beta] * kRadToDeg << " deg, " << NodeName(data, n % nodes) << ": "
      << ExcessText(magnitude, bound);
    return s.str();
  }
  return "";
}

ReceiverFlowTable::ReceiverFlowTable(ReceiverFlowTableData data, const std::string& origin)
    : data_(std::move(data)) {
  auto fail = [&](const std::string& problem) { return InputError(origin + ": " + problem); };
  if (!data_.box_min_R.allFinite()) throw fail("box_min_m: non-finite");
  for (int d = 0; d < 3; ++d) {
    if (!(data_.spacing_R[d] > 0.0) || !std::isfinite(data_.spacing_R[d])) {
      throw fail("spacing_m: spacing must be positive and finite");
    }
    if (data_.points[static_cast<std::size_t>(d)] < 2) throw fail("points: each must be >= 2");
  }
  nodes_per_case_ = static_cast<std::size_t>(data_.points[0]) *
                    static_cast<std::size_t>(data_.points[1]) *
                    static_cast<std::size_t>(data_.points[2]);
  if (nodes_per_case_ > kMaxNodes) throw fail("points: grid too large");
  for (const auto* axis : {&data_.airspeeds, &data_.alphas, &data_.betas}) {
    if (axis->empty()) throw fail("flight-condition axis is empty");
    for (std::size_t i = 0; i < axis->size(); ++i) {
      if (!std::isfinite((*axis)[i])) throw fail("flight-condition axis: non-finite value");
      if (i > 0 && !((*axis)[i] > (*axis)[i - 1])) {
        throw fail("flight-condition axis: values must be strictly increasing");
      }
    }
  }
  const std::size_t cases = data_.airspeeds.size() * data_.alphas.size() * data_.betas.size();
  if (cases > kMaxCases) throw fail("too many flight conditions");
  if (data_.increments_R.size() != cases * nodes_per_case_) {
    throw fail("expected " + std::to_string(cases * nodes_per_case_) + " increments, got " +
               std::to_string(data_.increments_R.size()));
  }
  for (const Vec3& v : data_.increments_R) {
    if (!v.allFinite()) throw fail("non-finite increment");
  }
  if (const std::string excess = FindUnboundedIncrement(data_); !excess.empty()) {
    throw fail(excess);
  }
  for (int d = 0; d < 3; ++d) {
    box_max_R_[d] =
        data_.box_min_R[d] +
        data_.spacing_R[d] * static_cast<double>(data_.points[static_cast<std::size_t>(d)] - 1);
  }
}

bool ReceiverFlowTable::Contains(const Vec3& p_R) const noexcept {
  for (int d = 0; d < 3; ++d) {
    if (!(p_R[d] >= data_.box_min_R[d] && p_R[d] <= box_max_R_[d])) return false;
  }
  return true;
}

Vec3 ReceiverFlowTable::Increment_R(const Vec3& p_R, double airspeed_mps, double alpha_rad,
                                    double beta_rad) const noexcept {
  if (!Contains(p_R)) return Vec3::Zero();
  // cell and fraction along x, y, z
  std::array<std::size_t, 3> i0{};
  std::array<double, 3> t{};
  for (int d = 0; d < 3; ++d) {
    const auto du = static_cast<std::size_t>(d);
    const double s = (p_R[d] - data_.box_min_R[d]) / data_.spacing_R[d];
    const auto last = static_cast<std::size_t>(data_.points[du] - 2);
    const double cell = std::floor(s);
    i0[du] = cell >= static_cast<double>(last) ? last : static_cast<std::size_t>(cell);
    t[du] = std::clamp(s - static_cast<double>(i0[du]), 0.0, 1.0);
  }
  // cell and fraction along V, alpha, beta (clamped)
  std::array<std::size_t, 3> c0{};
  std::array<double, 3> tc{};
  LocateOnAxis(data_.airspeeds, airspeed_mps, c0[0], tc[0]);
  LocateOnAxis(data_.alphas, alpha_rad, c0[1], tc[1]);
  LocateOnAxis(data_.betas, beta_rad, c0[2], tc[2]);
  const std::size_t n_alpha = data_.alphas.size();
  const std::size_t n_beta = data_.betas.size();
  const auto nx = static_cast<std::size_t>(data_.points[0]);
  const auto ny = static_cast<std::size_t>(data_.points[1]);

  Vec3 sum = Vec3::Zero();
  for (int corner = 0; corner < 64; ++corner) {
    std::array<std::size_t, 6> idx{};
    double w = 1.0;
    for (std::size_t d = 0; d < 6; ++d) {
      const bool up = ((corner >> d) & 1) != 0;
      const double f = d < 3 ? t[d] : tc[d - 3];
      w *= up ? f : 1.0 - f;
      idx[d] = (d < 3 ? i0[d] : c0[d - 3]) + (up ? 1u : 0u);
    }
    if (w == 0.0) continue;  // also keeps single-value axes (t = 0) inside their range
    const std::size_t case_index = (idx[3] * n_alpha + idx[4]) * n_beta + idx[5];
    const std::size_t node = (idx[2] * ny + idx[1]) * nx + idx[0];
    sum += w * data_.increments_R[case_index * nodes_per_case_ + node];
  }
  return sum;
}

void ReceiverFlowTable::Increments_R(std::span<const Vec3> p_R, double airspeed_mps,
                                     double alpha_rad, double beta_rad,
                                     std::span<Vec3> v_R) const noexcept {
  if (v_R.size() != p_R.size()) return;
  // cell and fraction along V, alpha, beta (clamped), once
  std::array<std::size_t, 3> c0{};
  std::array<double, 3> tc{};
  LocateOnAxis(data_.airspeeds, airspeed_mps, c0[0], tc[0]);
  LocateOnAxis(data_.alphas, alpha_rad, c0[1], tc[1]);
  LocateOnAxis(data_.betas, beta_rad, c0[2], tc[2]);
  const std::size_t n_alpha = data_.alphas.size();
  const std::size_t n_beta = data_.betas.size();
  const auto nx = static_cast<std::size_t>(data_.points[0]);
  const auto ny = static_cast<std::size_t>(data_.points[1]);
  // the eight cases (corner bits 3, 4, 5 of Increment_R): first node and the three factors
  std::array<std::size_t, 8> case_start{};
  std::array<std::array<double, 3>, 8> case_factor{};
  std::array<bool, 8> case_used{};
  for (std::size_t k = 0; k < 8; ++k) {
    std::array<std::size_t, 3> idx{};
    bool used = true;
    for (std::size_t d = 0; d < 3; ++d) {
      const bool up = ((k >> d) & 1u) != 0;
      case_factor[k][d] = up ? tc[d] : 1.0 - tc[d];
      idx[d] = c0[d] + (up ? 1u : 0u);
      used = used && case_factor[k][d] != 0.0;
    }
    case_used[k] = used;
    if (used) case_start[k] = ((idx[0] * n_alpha + idx[1]) * n_beta + idx[2]) * nodes_per_case_;
  }
  for (std::size_t i = 0; i < p_R.size(); ++i) {
    const Vec3& p = p_R[i];
    if (!Contains(p)) {
      v_R[i] = Vec3::Zero();
      continue;
    }
    // cell and fraction along x, y, z
    std::array<std::size_t, 3> i0{};
    std::array<double, 3> t{};
    for (int d = 0; d < 3; ++d) {
      const auto du = static_cast<std::size_t>(d);
      const double s = (p[d] - data_.box_min_R[d]) / data_.spacing_R[d];
      const auto last = static_cast<std::size_t>(data_.points[du] - 2);
      const double cell = std::floor(s);
      i0[du] = cell >= static_cast<double>(last) ? last : static_cast<std::size_t>(cell);
      t[du] = std::clamp(s - static_cast<double>(i0[du]), 0.0, 1.0);
    }
    // the eight spatial corners' weights (fx fy) fz and nodes, once per point
    std::array<double, 8> w_node{};
    std::array<std::size_t, 8> node{};
    for (std::size_t c = 0; c < 8; ++c) {
      double w = 1.0;
      std::array<std::size_t, 3> node_idx{};
      for (std::size_t d = 0; d < 3; ++d) {
        const bool up = ((c >> d) & 1u) != 0;
        w *= up ? t[d] : 1.0 - t[d];
        node_idx[d] = i0[d] + (up ? 1u : 0u);
      }
      w_node[c] = w;
      node[c] = (node_idx[2] * ny + node_idx[1]) * nx + node_idx[0];
    }
    // the corners in Increment_R's order (x fastest, beta slowest) with its products
    // ((((fx fy) fz) fV) falpha) fbeta
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = 0; k < 8; ++k) {
      if (!case_used[k]) continue;
      const std::array<double, 3>& f = case_factor[k];
      const Vec3* values = data_.increments_R.data() + case_start[k];
      for (std::size_t c = 0; c < 8; ++c) {
        const double w = w_node[c] * f[0] * f[1] * f[2];
        if (w == 0.0) continue;
        sum += w * values[node[c]];
      }
    }
    v_R[i] = sum;
  }
}

ReceiverFlowTable ParseReceiverFlowTable(const std::string& text, const std::string& origin) {
  Reader reader(text, origin);
  ReceiverFlowTableData data;

  // header: magic word and version
  Line line;
  if (!reader.Next(line)) {
    throw reader.Error(reader.end_line(), "aar_flow_table", "truncated: empty file");
  }
  if (line.fields.front() != "aar_flow_table" || line.fields.size() != 2) {
    throw reader.Error(line.number, "aar_flow_table",
                       "not a flow table: expected 'aar_flow_table " +
                           std::to_string(kFlowTableFormatVersion) + "'");
  }
  if (line.fields[1] != std::to_string(kFlowTableFormatVersion)) {
    throw reader.Error(line.number, "aar_flow_table",
                       "unsupported version '" + line.fields[1] + "' (this program reads version " +
                           std::to_string(kFlowTableFormatVersion) + ")");
  }
  line = reader.Require("frame");
  if (line.fields.front() != "frame" || line.fields.size() != 2 || line.fields[1] != "R") {
    throw reader.Error(line.number, "frame", "expected 'frame R'");
  }

  // grid
  const std::vector<double> box_min = reader.Numbers("box_min_m", 3);
  const Line spacing_line = reader.Require("spacing_m");
  for (int d = 0; d < 3; ++d) data.box_min_R[d] = box_min[static_cast<std::size_t>(d)];
  {
    if (spacing_line.fields.front() != "spacing_m" || spacing_line.fields.size() != 4) {
      throw reader.Error(spacing_line.number, "spacing_m", "expected 'spacing_m DX DY DZ'");
    }
    for (int d = 0; d < 3; ++d) {
      const std::string& token = spacing_line.fields[static_cast<std::size_t>(d) + 1];
      const double dx = reader.Number(spacing_line, "spacing_m", token);
      if (!(dx > 0.0)) {
        throw reader.Error(spacing_line.number, "spacing_m",
                           "spacing must be positive, got " + token);
      }
      data.spacing_R[d] = dx;
    }
  }
  const Line points_line = reader.Require("points");
  if (points_line.fields.front() != "points" || points_line.fields.size() != 4) {
    throw reader.Error(points_line.number, "points", "expected 'points NX NY NZ'");
  }
  double nodes = 1.0;
  for (std::size_t d = 0; d < 3; ++d) {
    const std::string& token = points_line.fields[d + 1];
    const double n = reader.Number(points_line, "points", token);
    if (n < 2.0 || n != std::floor(n) || n > static_cast<double>(kMaxNodes)) {
      throw reader.Error(points_line.number, "points",
                         "each must be an integer >= 2, got '" + token + "'");
    }
    data.points[d] = static_cast<int>(n);
    nodes *= n;
  }
  if (nodes > static_cast<double>(kMaxNodes)) {
    throw reader.Error(points_line.number, "points", "grid of more than 1e7 nodes");
  }

  // flight-condition axes
  data.airspeeds = reader.Axis("airspeed_mps", 0.0, 1000.0, true);
  data.alphas = reader.Axis("alpha_deg", -90.0, 90.0, true);
  data.betas = reader.Axis("beta_deg", -90.0, 90.0, true);
  const std::vector<double> alphas_deg = data.alphas;
  const std::vector<double> betas_deg = data.betas;
  for (double& a : data.alphas) a *= kDegToRad;
  for (double& b : data.betas) b *= kDegToRad;
  const std::size_t cases = data.airspeeds.size() * data.alphas.size() * data.betas.size();
  if (cases > kMaxCases) {
    throw reader.Error(line.number, "beta_deg", "more than 1e4 flight conditions");
  }

  // cases
  const auto n_nodes = static_cast<std::size_t>(nodes);
  const double bound = IncrementBound(data);
  data.increments_R.reserve(cases * n_nodes);
  for (std::size_t iv = 0; iv < data.airspeeds.size(); ++iv) {
    for (std::size_t ia = 0; ia < alphas_deg.size(); ++ia) {
      for (std::size_t ib = 0; ib < betas_deg.size(); ++ib) {
        const std::size_t case_number = (iv * alphas_deg.size() + ia) * betas_deg.size() + ib + 1;
        std::ostringstream expected;
        expected << "case " << data.airspeeds[iv] << " " << alphas_deg[ia] << " " << betas_deg[ib];
        const std::string case_name =
            "case " + std::to_string(case_number) + " of " + std::to_string(cases);
        Line c;
        if (!reader.Next(c)) {
          throw reader.Error(reader.end_line(), "case",
                             "truncated: end of file before " + case_name);
        }
        if (c.fields.front() != "case" || c.fields.size() != 4) {
          throw reader.Error(c.number, "case",
                             "expected '" + expected.str() + "' (" + case_name + "), got '" +
                                 c.fields.front() + "' with " +
                                 std::to_string(c.fields.size() - 1) + " values");
        }
        const double v = reader.Number(c, "case", c.fields[1]);
        const double a = reader.Number(c, "case", c.fields[2]);
        const double b = reader.Number(c, "case", c.fields[3]);
        if (!SameValue(v, data.airspeeds[iv]) || !SameValue(a, alphas_deg[ia]) ||
            !SameValue(b, betas_deg[ib])) {
          throw reader.Error(c.number, "case",
                             "expected '" + expected.str() + "' (" + case_name +
                                 ": V slowest, beta fastest), got 'case " + c.fields[1] + " " +
                                 c.fields[2] + " " + c.fields[3] + "'");
        }
        for (std::size_t n = 0; n < n_nodes; ++n) {
          Line u;
          if (!reader.Next(u)) {
            throw reader.Error(reader.end_line(), "increment",
                               "truncated: end of file after " + std::to_string(n) + " of " +
                                   std::to_string(n_nodes) + " nodes of " + case_name);
          }
          if (u.fields.size() != 3) {
            throw reader.Error(u.number, "increment",
                               "expected 3 values U V W (node " + std::to_string(n + 1) + " of " +
                                   std::to_string(n_nodes) + " of " + case_name + "), got " +
                                   std::to_string(u.fields.size()) + " fields");
          }
          const Vec3 increment(reader.Number(u, "increment", u.fields[0]),
                               reader.Number(u, "increment", u.fields[1]),
                               reader.Number(u, "increment", u.fields[2]));
          if (increment.norm() > bound) {
            throw reader.Error(u.number, "increment",
                               NodeName(data, n) + " of " + case_name + ": " +
                                   ExcessText(increment.norm(), bound));
          }
          data.increments_R.push_back(increment);
        }
      }
    }
  }

  // trailer
  Line end;
  if (!reader.Next(end)) {
    throw reader.Error(reader.end_line(), "end", "truncated: end of file, expected 'end'");
  }
  if (end.fields.front() != "end" || end.fields.size() != 1) {
    throw reader.Error(end.number, "end",
                       "expected 'end' after the last case, got '" + end.fields.front() +
                           "' (more nodes or cases than the header declares)");
  }
  if (Line extra; reader.Next(extra)) {
    throw reader.Error(extra.number, "end", "unexpected content after 'end'");
  }
  return ReceiverFlowTable(std::move(data), origin);
}

ReceiverFlowTable LoadReceiverFlowTable(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open flow table");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read flow table");
  return ParseReceiverFlowTable(text.str(), path);
}

void WriteReceiverFlowTable(const ReceiverFlowTableData& data, std::ostream& out, int decimals) {
  out << "aar_flow_table " << kFlowTableFormatVersion << "\n";
  std::istringstream comment(data.comment);
  for (std::string c; std::getline(comment, c);) out << "# " << c << "\n";
  out << std::setprecision(12) << "frame R\n"
      << "box_min_m " << data.box_min_R.x() << " " << data.box_min_R.y() << " "
      << data.box_min_R.z() << "\n"
      << "spacing_m " << data.spacing_R.x() << " " << data.spacing_R.y() << " "
      << data.spacing_R.z() << "\n"
      << "points " << data.points[0] << " " << data.points[1] << " " << data.points[2] << "\n";
  auto axis = [&](const char* key, const std::vector<double>& values, double scale) {
    out << key << " " << values.size();
    for (const double v : values) out << " " << v * scale;
    out << "\n";
  };
  axis("airspeed_mps", data.airspeeds, 1.0);
  axis("alpha_deg", data.alphas, kRadToDeg);
  axis("beta_deg", data.betas, kRadToDeg);
  const std::size_t nodes = static_cast<std::size_t>(data.points[0]) *
                            static_cast<std::size_t>(data.points[1]) *
                            static_cast<std::size_t>(data.points[2]);
  std::size_t k = 0;
  for (const double v : data.airspeeds) {
    for (const double a : data.alphas) {
      for (const double b : data.betas) {
        out << std::defaultfloat << std::setprecision(12) << "case " << v << " " << a * kRadToDeg
            << " " << b * kRadToDeg << "\n"
            << std::fixed << std::setprecision(decimals);
        for (std::size_t n = 0; n < nodes && k < data.increments_R.size(); ++n, ++k) {
          const Vec3& u = data.increments_R[k];
          // avoid "-0.000": print a rounded zero without sign
          auto print = [&](double x) {
            const double scale = std::pow(10.0, decimals);
            const double r = std::round(x * scale) / scale;
            out << (r == 0.0 ? 0.0 : r);
          };
          print(u.x());
          out << " ";
          print(u.y());
          out << " ";
          print(u.z());
          out << "\n";
        }
      }
    }
  }
  out << "end\n";
}

}  // namespace aar
