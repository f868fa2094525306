#include "core/config/receiver_table_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/common/units.hpp"
#include "core/config/input_file.hpp"
#include "core/config/number_field.hpp"

namespace aar {
namespace {

/// Relative tolerance between a case line and the axis values (printing round-off) [-].
constexpr double kCaseMatchTolerance = 1e-9;
/// Shortest increment line, "0 0 0" and its newline [bytes].
constexpr std::size_t kLeastIncrementBytes = 6;
/// Shortest case line, "case 1 1 1" and its newline [bytes].
constexpr std::size_t kLeastCaseBytes = 11;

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
    double value = 0.0;
    std::string why;
    if (!ParseFiniteNumber(token, value, why)) throw Error(line.number, field, why);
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
    if (count < 1.0 || count > static_cast<double>(kMaxFlowTableCases) ||
        count != std::floor(count)) {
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

/// True if a and b agree to the relative case-match tolerance.
bool SameValue(double a, double b) {
  return std::abs(a - b) <= kCaseMatchTolerance * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

/// The magic word, the version and the frame line.
void ReadPreamble(Reader& reader) {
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
}

/// The grid's corner, spacing and points into `data`; returns the number of nodes [-] and sets
/// `points_line_number` to the line of the points.
std::size_t ReadGrid(Reader& reader, ReceiverFlowTableData& data, int& points_line_number) {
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
    if (n < 2.0 || n != std::floor(n) || n > static_cast<double>(kMaxFlowTableNodes)) {
      throw reader.Error(points_line.number, "points",
                         "each must be an integer >= 2, got '" + token + "'");
    }
    data.points[d] = static_cast<int>(n);
    nodes *= n;
  }
  if (nodes > static_cast<double>(kMaxFlowTableNodes)) {
    throw reader.Error(points_line.number, "points", "grid of more than 1e7 nodes");
  }

  points_line_number = points_line.number;
  return static_cast<std::size_t>(nodes);
}

/// The flight-condition axes into `data` (angles in rad), their values as written in
/// `alphas_deg`, `betas_deg` [deg]; returns the number of cases [-].
std::size_t ReadAxes(Reader& reader, ReceiverFlowTableData& data, std::vector<double>& alphas_deg,
                     std::vector<double>& betas_deg) {
  data.airspeeds = reader.Axis("airspeed_mps", 0.0, 1000.0, true);
  data.alphas = reader.Axis("alpha_deg", -90.0, 90.0, true);
  data.betas = reader.Axis("beta_deg", -90.0, 90.0, true);
  alphas_deg = data.alphas;
  betas_deg = data.betas;
  for (double& a : data.alphas) a *= kDegToRad;
  for (double& b : data.betas) b *= kDegToRad;
  const std::size_t cases = data.airspeeds.size() * data.alphas.size() * data.betas.size();
  if (cases > kMaxFlowTableCases) {
    // the line just read is the beta_deg axis
    throw reader.Error(reader.end_line() - 1, "beta_deg", "more than 1e4 flight conditions");
  }

  return cases;
}

/// Refuses a header whose nodes x cases cannot fit in `text_bytes`, before anything is
/// allocated for them: every increment line holds at least "0 0 0\n", every case line at least
/// "case 1 1 1\n".
void CheckClaimAgainstSize(const Reader& reader, int points_line_number, std::size_t n_nodes,
                           std::size_t cases, std::size_t text_bytes) {
  const double least_bytes =
      static_cast<double>(cases) *
      (static_cast<double>(n_nodes) * static_cast<double>(kLeastIncrementBytes) +
       static_cast<double>(kLeastCaseBytes));
  if (least_bytes > static_cast<double>(text_bytes)) {
    throw reader.Error(points_line_number, "points",
                       std::to_string(n_nodes) + " nodes x " + std::to_string(cases) +
                           " flight conditions need at least " + FormatNumber(least_bytes) +
                           " bytes of increments, the table has " + std::to_string(text_bytes) +
                           " bytes in all");
  }
}

/// Every case's header line and increments into `data`.
void ReadCases(Reader& reader, ReceiverFlowTableData& data, const std::vector<double>& alphas_deg,
               const std::vector<double>& betas_deg, std::size_t n_nodes, std::size_t cases) {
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
                               FlowTableNodeName(data, n) + " of " + case_name + ": " +
                                   FlowTableExcessText(increment.norm(), bound));
          }
          data.increments_R.push_back(increment);
        }
      }
    }
  }
}

/// The closing 'end' and nothing after it.
void ReadTrailer(Reader& reader) {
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
}

}  // namespace

ReceiverFlowTable ParseReceiverFlowTable(const std::string& text, const std::string& origin) {
  Reader reader(text, origin);
  ReceiverFlowTableData data;
  ReadPreamble(reader);
  int points_line_number = 0;
  const std::size_t n_nodes = ReadGrid(reader, data, points_line_number);
  std::vector<double> alphas_deg;
  std::vector<double> betas_deg;
  const std::size_t cases = ReadAxes(reader, data, alphas_deg, betas_deg);
  CheckClaimAgainstSize(reader, points_line_number, n_nodes, cases, text.size());
  ReadCases(reader, data, alphas_deg, betas_deg, n_nodes, cases);
  ReadTrailer(reader);
  return ReceiverFlowTable(std::move(data), origin);
}

ReceiverFlowTable LoadReceiverFlowTable(const std::string& path) {
  return ParseReceiverFlowTable(ReadInputFile(path, "flow table", kMaxFlowTableFileBytes), path);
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
