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

namespace {

/// Walks a parsed document once (aliased collections once), rejecting complex and repeated keys.
class StructureCheck {
 public:
  explicit StructureCheck(const Origin& origin) : origin_(origin) {}

  void Walk(const YAML::Node& n, const std::string& path) {
    if (!n.IsMap() && !n.IsSequence()) return;
    // an alias shares its anchor's node, whose mark is the anchor's position in the text
    if (!seen_.insert(n.Mark().pos).second) return;
    if (n.IsSequence()) {
      std::size_t i = 0;
      for (const auto& e : n) Walk(e, path + "[" + std::to_string(i++) + "]");
      return;
    }
    std::map<std::string, int> lines;  // key -> 1-based line of its first occurrence
    for (const auto& kv : n) {
      const int line = kv.first.Mark().line + 1;
      if (kv.first.IsMap() || kv.first.IsSequence()) {
        Raise(origin_, At(line) + ": a key " + (path.empty() ? "at top level" : "in " + path) +
                           " is a " + (kv.first.IsMap() ? "mapping" : "list") +
                           ": keys must be plain words (YAML complex keys are not supported)");
      }
      const std::string key = kv.first.IsNull() ? std::string("null") : kv.first.Scalar();
      const std::string dotted = path.empty() ? key : path + "." + key;
      const auto [it, fresh] = lines.emplace(key, line);
      if (!fresh) {
        Raise(origin_, At(line) + ": key '" + dotted + "' is given twice (lines " +
                           std::to_string(it->second) + " and " + std::to_string(line) + ")");
      }
      Walk(kv.second, dotted);
    }
  }

 private:
  [[nodiscard]] std::string At(int line) const {
    return (origin_.file.empty() ? std::string("<text>") : origin_.file) + ":" +
           std::to_string(line);
  }

  const Origin& origin_;
  std::set<int> seen_;  // text positions of the collections walked
};

}  // namespace

YAML::Node LoadYaml(const std::string& text, const Origin& origin, bool require_keys) {
  const std::string name = origin.file.empty() ? std::string("<text>") : origin.file;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Raise(origin, name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (require_keys && (!root.IsDefined() || root.IsNull() || (root.IsMap() && root.size() == 0))) {
    Raise(origin, name + ":1: no keys (the file is empty or only comments)");
  }
  StructureCheck(origin).Walk(root, "");
  return root;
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
  if (node_ && node_.IsMap()) {
    // LoadYaml has checked every key to be a plain scalar given once
    entries_.reserve(node_.size());
    for (const auto& kv : node_) entries_.push_back({kv.first.Scalar(), kv.first, kv.second});
  }
}

const Reader::Entry* Reader::Find(const char* key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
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

bool Reader::Has(const char* key) const { return Find(key) != nullptr; }

void Reader::Require(const char* key, const char* what) const {
  if (!Has(key))
    Fail(WhereDotted(Key(key), node_), "missing key '" + Key(key) + "' (" + what + ")");
}

void Reader::Finish() const {
  for (const Entry& e : entries_) {
    if (!e.taken) Fail(Where(e.key, e.key_node), "unknown key '" + prefix_ + e.key + "'");
  }
}

std::string Reader::WhereIs(const std::string& key) const {
  const Entry* e = Find(key.c_str());
  return WhereDotted(Key(key), e != nullptr ? e->value : node_);
}

void Reader::Fail(const std::string& where, const std::string& what) const {
  Raise(*origin_, where + ": " + what);
}

YAML::Node Reader::Take(const char* key) {
  for (Entry& e : entries_) {
    if (e.key != key) continue;
    e.taken = true;
    if (e.value.Mark().line >= 0) origin_->lines[prefix_ + key] = e.value.Mark().line + 1;
    return e.value;
  }
  // one undefined node for every absent key: yaml-cpp allocates a node store per constructed
  // node, and most keys of a file are absent; the readers only test and read what they take
  static const YAML::Node absent(YAML::NodeType::Undefined);
  return absent;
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
  // a value of the 1 MiB a file may hold stays readable in a one-line message
  constexpr std::size_t kShownChars = 60;
  if (n.IsScalar() && n.Scalar().size() > kShownChars) {
    return "'" + n.Scalar().substr(0, kShownChars) + "...' (" + std::to_string(n.Scalar().size()) +
           " characters)";
  }
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace aar::schema
