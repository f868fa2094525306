#include "core/config/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/errors.hpp"

namespace aar::schema {

Rule Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
Rule NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
Rule Closed(double lo, double hi) { return {lo, hi, false, false}; }

std::string Describe(const Rule& r, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool has_lo = std::isfinite(r.lo);
  const bool has_hi = std::isfinite(r.hi);
  if (has_lo && !has_hi) return std::string(r.lo_open ? "> " : ">= ") + FormatNumber(r.lo) + u;
  if (!has_lo && has_hi) return std::string(r.hi_open ? "< " : "<= ") + FormatNumber(r.hi) + u;
  return "in " + std::string(r.lo_open ? "(" : "[") + FormatNumber(r.lo) + ", " +
         FormatNumber(r.hi) + (r.hi_open ? ")" : "]") + u;
}

bool Satisfies(const Rule& r, double v) {
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return false;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return false;
  return true;
}

void Raise(const Origin& origin, const std::string& message) {
  if (origin.error == ErrorKind::kInput) throw InputError(message);
  throw ConfigError(message);
}

std::string WhereKey(const Origin& origin, const std::string& dotted) {
  if (origin.overridden.count(dotted) != 0) return "--set " + dotted;
  std::string where = origin.file.empty() ? "<defaults>" : origin.file;
  const auto it = origin.lines.find(dotted);
  if (it != origin.lines.end()) where += ":" + std::to_string(it->second);
  return where;
}

Reader::Reader(YAML::Node node, std::string prefix, Origin* origin)
    : node_(std::move(node)), prefix_(std::move(prefix)), origin_(origin) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    const std::string self = prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1);
    Fail(WhereDotted(self, node_), self + ": expected a mapping of keys, got " + Show(node_));
  }
}

void Reader::Number(const char* key, double& field, const char* unit, Rule rule, double scale) {
  const YAML::Node n = Take(key);
  if (!n) return;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    Fail(Where(key, n), Key(key) + ": expected a number in " + unit + ", got " + Show(n));
  }
  if (!std::isfinite(v)) {
    Fail(Where(key, n), Key(key) + " = " + n.Scalar() + " " + unit + ": must be finite");
  }
  if (!Satisfies(rule, v)) {
    Fail(Where(key, n),
         Key(key) + " = " + n.Scalar() + " " + unit + ": must be " + Describe(rule, unit));
  }
  field = v * scale;
}

void Reader::Integer(const char* key, int& field, int lo, int hi) {
  const YAML::Node n = Take(key);
  if (!n) return;
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    Fail(Where(key, n), Key(key) + ": expected an integer, got " + Show(n));
  }
  if (v < lo || v > hi) {
    Fail(Where(key, n), Key(key) + " = " + n.Scalar() + ": must be an integer in [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  field = static_cast<int>(v);
}

void Reader::Integers(const char* key, std::vector<int>& field, int lo, int hi,
                      std::size_t max_items) {
  const YAML::Node n = Take(key);
  if (!n) return;
  if (!n.IsSequence())
    Fail(Where(key, n), Key(key) + ": expected a list of integers, got " + Show(n));
  if (n.size() > max_items) {
    Fail(Where(key, n), Key(key) + " has " + std::to_string(n.size()) + " entries: at most " +
                            std::to_string(max_items) + " are supported");
  }
  std::vector<int> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string name = Key(key) + "[" + std::to_string(i) + "]";
    long long v = 0;
    if (!e.IsScalar() || !YAML::convert<long long>::decode(e, v)) {
      Fail(Where(key, n), name + ": expected an integer, got " + Show(e));
    }
    if (v < lo || v > hi) {
      Fail(Where(key, n), name + " = " + e.Scalar() + ": must be an integer in [" +
                              std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    values.push_back(static_cast<int>(v));
  }
  field = values;
}

void Reader::Bool(const char* key, bool& field) {
  const YAML::Node n = Take(key);
  if (!n) return;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    Fail(Where(key, n), Key(key) + ": expected true or false, got " + Show(n));
  }
  field = v;
}

void Reader::Text(const char* key, std::string& field, bool is_path) {
  const YAML::Node n = Take(key);
  if (!n) return;
  if (!n.IsScalar()) Fail(Where(key, n), Key(key) + ": expected a string, got " + Show(n));
  field = n.Scalar();
  if (is_path && !field.empty() && !origin_->file.empty() &&
      std::filesystem::path(field).is_relative() && origin_->overridden.count(prefix_ + key) == 0) {
    field = (std::filesystem::path(origin_->file).parent_path() / field).lexically_normal();
  }
}

void Reader::Texts(const char* key, std::vector<std::string>& field) {
  const YAML::Node n = Take(key);
  if (!n) return;
  if (!n.IsSequence()) {
    Fail(Where(key, n), Key(key) + ": expected a list of strings, got " + Show(n));
  }
  field.clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    if (!e.IsScalar()) {
      Fail(WhereDotted(Key(key), e),
           Key(key) + "[" + std::to_string(i) + "]: expected a string, got " + Show(e));
    }
    field.push_back(e.Scalar());
  }
}

bool Reader::Has(const char* key) const { return node_ && node_.IsMap() && node_[key].IsDefined(); }

void Reader::Require(const char* key, const char* what) const {
  if (!Has(key))
    Fail(WhereDotted(Key(key), node_), "missing key '" + Key(key) + "' (" + what + ")");
}

void Reader::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (taken_.count(k) == 0) {
      Fail(Where(k, kv.first), "unknown key '" + prefix_ + k + "'");
    }
  }
}

std::string Reader::WhereIs(const std::string& key) const {
  const YAML::Node n = (node_ && node_.IsMap()) ? node_[key] : YAML::Node();
  return WhereDotted(Key(key), n.IsDefined() ? n : node_);
}

void Reader::Fail(const std::string& where, const std::string& what) const {
  Raise(*origin_, where + ": " + what);
}

YAML::Node Reader::Take(const char* key) {
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  taken_.insert(key);
  YAML::Node n = node_[key];
  if (!n.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  if (n.Mark().line >= 0) origin_->lines[prefix_ + key] = n.Mark().line + 1;
  return n;
}

double Reader::Element(const char* key, const YAML::Node& list, std::size_t i, const char* unit,
                       const Rule& rule) const {
  double v = 0.0;
  const YAML::Node e = list[i];
  const std::string name = Key(key) + "[" + std::to_string(i) + "]";
  if (!e.IsScalar() || !YAML::convert<double>::decode(e, v)) {
    Fail(Where(key, list), name + ": expected a number in " + unit + ", got " + Show(e));
  }
  if (!std::isfinite(v)) Fail(Where(key, list), name + " = " + e.Scalar() + ": must be finite");
  if (!Satisfies(rule, v)) {
    Fail(Where(key, list),
         name + " = " + e.Scalar() + " " + unit + ": must be " + Describe(rule, unit));
  }
  return v;
}

void Reader::CheckList(const char* key, const YAML::Node& n, std::size_t max_items) const {
  if (!n.IsSequence()) Fail(Where(key, n), Key(key) + ": expected a list, got " + Show(n));
  if (n.size() > max_items) {
    Fail(Where(key, n), Key(key) + " has " + std::to_string(n.size()) + " entries: at most " +
                            std::to_string(max_items) + " are supported");
  }
}

std::string Reader::Where(const std::string& key, const YAML::Node& n) const {
  return WhereDotted(prefix_ + key, n);
}

std::string Reader::WhereDotted(const std::string& dotted, const YAML::Node& n) const {
  for (const auto& o : origin_->overridden) {
    if (dotted == o || dotted.rfind(o + ".", 0) == 0 || dotted.rfind(o + "[", 0) == 0) {
      return "--set " + o;
    }
  }
  std::string where = origin_->file.empty() ? "<defaults>" : origin_->file;
  if (n.IsDefined() && n.Mark().line >= 0) where += ":" + std::to_string(n.Mark().line + 1);
  return where;
}

std::string Reader::Show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace aar::schema
