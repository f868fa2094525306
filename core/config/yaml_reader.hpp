#pragma once
/// \file
/// Reading validated YAML into plain structs, key by key (the configuration of DESIGN §7 and the
/// scenario files use it alike). Every value is checked for type, finiteness and range as it is
/// read; every key of a mapping that was not read is an error; a failure throws one line naming
/// the file and line (or the --set override), the dotted key, the value and its unit. Not
/// real-time safe (allocates and throws). Only core/ sources include this header (it includes
/// yaml-cpp, which aar_core links privately).

#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/common/format.hpp"

namespace aar::schema {

/// A numeric rule: lower and upper bounds, each open or closed.
struct Rule {
  double lo = -std::numeric_limits<double>::infinity();  ///< lower bound
  double hi = std::numeric_limits<double>::infinity();   ///< upper bound
  bool lo_open = false;                                  ///< lo excluded
  bool hi_open = false;                                  ///< hi excluded
};

/// (0, inf).
Rule Positive();
/// [0, inf).
Rule NonNegative();
/// [lo, hi].
Rule Closed(double lo, double hi);

/// `v` with up to 10 significant digits, as messages show numbers.
using ::aar::FormatNumber;
/// The rule in words: ">= 0 m", "in (0, 200] m", ...
std::string Describe(const Rule& rule, const std::string& unit);
/// True when `v` satisfies the rule (NaN never does).
bool Satisfies(const Rule& rule, double v);

/// Which exception a failed read throws.
enum class ErrorKind {
  kConfig,  ///< aar::ConfigError (configuration files)
  kInput,   ///< aar::InputError (scenario and other input files)
};

/// Where values came from: the file, and which dotted keys were overridden with --set.
struct Origin {
  std::string file;                      ///< file name as given ("" = built-in defaults)
  std::set<std::string> overridden;      ///< dotted keys set on the command line
  std::map<std::string, int> lines;      ///< dotted key -> 1-based line in the file
  ErrorKind error = ErrorKind::kConfig;  ///< exception type of a failure
};

/// Throws the exception of `origin.error` with `message`.
[[noreturn]] void Raise(const Origin& origin, const std::string& message);

/// Parses YAML text for `origin` and checks its structure before any key is read: a syntax error,
/// a key that is not a plain scalar (a YAML complex key such as `? [a, b]`) and a key given twice
/// in one mapping (both lines named) throw the origin's exception with "file:line". With
/// `require_keys`, a document without keys (empty, only comments, or null) is an error "no keys".
/// Aliases are walked once, so an alias bomb costs its text, not its expansion.
YAML::Node LoadYaml(const std::string& text, const Origin& origin, bool require_keys);

/// "file:line" of a dotted key read earlier (or "--set key" when overridden), for cross-field
/// rules checked after reading.
std::string WhereKey(const Origin& origin, const std::string& dotted);

/// Reads a YAML mapping into structs, key by key; every key it does not read is an error.
class Reader {
 public:
  /// Reads `node` (a mapping, or null/undefined for "all defaults"); `prefix` is the dotted path
  /// of the mapping with a trailing '.' ("" at top level). `origin` outlives the reader.
  Reader(YAML::Node node, std::string prefix, Origin* origin);

  /// A number with a rule; `scale` converts the file's unit to SI (e.g. deg -> rad).
  void Number(const char* key, double& field, const char* unit, Rule rule, double scale = 1.0);
  /// An integer with inclusive bounds.
  void Integer(const char* key, int& field, int lo, int hi);
  /// A list of integers with inclusive bounds and at most `max_items` entries.
  void Integers(const char* key, std::vector<int>& field, int lo, int hi, std::size_t max_items);
  /// A boolean (true/false).
  void Bool(const char* key, bool& field);
  /// A string; with `is_path`, resolved against the file's folder.
  void Text(const char* key, std::string& field, bool is_path = false);
  /// A list of strings.
  void Texts(const char* key, std::vector<std::string>& field);

  /// True when the mapping has `key` (does not read it).
  [[nodiscard]] bool Has(const char* key) const;
  /// Fails unless the mapping has `key`; `what` describes it ("a number in s").
  void Require(const char* key, const char* what) const;

  /// One of a fixed set of words.
  template <class E>
  void Enum(const char* key, E& field, const std::vector<std::pair<const char*, E>>& words) {
    const YAML::Node n = Take(key);
    if (!n) return;
    std::string allowed;
    for (const auto& [word, value] : words) {
      if (n.IsScalar() && n.Scalar() == word) {
        field = value;
        return;
      }
      allowed += (allowed.empty() ? "" : "|") + std::string(word);
    }
    Fail(Where(key, n), Key(key) + " = " + Show(n) + ": must be one of " + allowed);
  }

  /// A fixed-length list of numbers, each with the same rule.
  template <std::size_t N>
  void Numbers(const char* key, std::array<double, N>& field, const char* unit, Rule rule) {
    const YAML::Node n = Take(key);
    if (!n) return;
    if (!n.IsSequence() || n.size() != N) {
      Fail(Where(key, n), Key(key) + ": expected a list of " + std::to_string(N) + " numbers in " +
                              unit + ", got " + Show(n));
    }
    for (std::size_t i = 0; i < N; ++i) {
      field[i] = Element(key, n, i, unit, rule);
    }
  }

  /// A nested mapping.
  template <class F>
  void Section(const char* key, F&& read) {
    const YAML::Node n = Take(key);
    Reader child(n ? n : YAML::Node(), prefix_ + key + ".", origin_);
    read(child);
    child.Finish();
  }

  /// A list of mappings, each read by `read(reader, item)`.
  template <class T, class F>
  void List(const char* key, std::vector<T>& items, std::size_t max_items, F&& read) {
    const YAML::Node n = Take(key);
    if (!n) return;
    CheckList(key, n, max_items);
    items.assign(n.size(), T{});
    for (std::size_t i = 0; i < n.size(); ++i) {
      Reader child(n[i], prefix_ + key + "[" + std::to_string(i) + "].", origin_);
      read(child, items[i]);
      child.Finish();
    }
  }

  /// Rejects every key of the mapping that was not read.
  void Finish() const;

  /// The dotted name of `key` in this mapping.
  [[nodiscard]] std::string Key(const std::string& key) const { return prefix_ + key; }

  /// "file:line" of `key` of this mapping, or of the mapping itself when the key is absent.
  [[nodiscard]] std::string WhereIs(const std::string& key) const;

  /// Throws the origin's exception, prefixed with `where`.
  [[noreturn]] void Fail(const std::string& where, const std::string& what) const;

 private:
  // the value of `key`, marked read; an absent key gives a shared undefined node (never assign
  // through the result)
  YAML::Node Take(const char* key);
  [[nodiscard]] double Element(const char* key, const YAML::Node& list, std::size_t i,
                               const char* unit, const Rule& rule) const;
  void CheckList(const char* key, const YAML::Node& n, std::size_t max_items) const;
  [[nodiscard]] std::string Where(const std::string& key, const YAML::Node& n) const;
  [[nodiscard]] std::string WhereDotted(const std::string& dotted, const YAML::Node& n) const;
  static std::string Show(const YAML::Node& n);

  /// One key of the mapping, its value and whether it was read.
  struct Entry {
    std::string key;      ///< the key's text
    YAML::Node key_node;  ///< the key (its mark names the line)
    YAML::Node value;     ///< its value
    bool taken = false;   ///< read by a Take
  };
  /// The entry of `key`, or nullptr.
  [[nodiscard]] const Entry* Find(const char* key) const;

  YAML::Node node_;
  std::string prefix_;
  Origin* origin_;
  // the mapping's keys in one pass at construction: yaml-cpp finds a key by converting every key
  // of the mapping to text, so a look-up per read key was a third of a small file's load
  std::vector<Entry> entries_;
};

}  // namespace aar::schema
