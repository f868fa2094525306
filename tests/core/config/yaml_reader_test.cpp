#include "core/config/yaml_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "core/config/config.hpp"

namespace aar::schema {
namespace {

/// The message of the exception `read` throws, checking its type.
template <class Error, class F>
std::string MessageOf(F&& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing thrown";
  return "";
}

TEST(YamlReader, ErrorKindSelectsTheException) {
  const YAML::Node root = YAML::Load("a: 1\nb: -2\n");
  Origin config_origin;
  config_origin.file = "c.yaml";
  Origin input_origin = config_origin;
  input_origin.error = ErrorKind::kInput;
  double b = 0.0;
  const std::string m1 = MessageOf<ConfigError>([&] {
    Reader r(root, "", &config_origin);
    r.Number("b", b, "m", Positive());
  });
  EXPECT_EQ(m1, "c.yaml:2: b = -2 m: must be > 0 m");
  const std::string m2 = MessageOf<InputError>([&] {
    Reader r(root, "", &input_origin);
    r.Number("b", b, "m", Positive());
  });
  EXPECT_EQ(m2, "c.yaml:2: b = -2 m: must be > 0 m");
}

TEST(YamlReader, RequireHasAndFinish) {
  const YAML::Node root = YAML::Load("x:\n  a: 1\n  extra: 2\n");
  Origin origin;
  origin.file = "r.yaml";
  origin.error = ErrorKind::kInput;
  Reader top(root, "", &origin);
  EXPECT_TRUE(top.Has("x"));
  EXPECT_FALSE(top.Has("y"));
  EXPECT_EQ(MessageOf<InputError>([&] { top.Require("y", "a mapping"); }),
            "r.yaml:1: missing key 'y' (a mapping)");
  const std::string unknown = MessageOf<InputError>([&] {
    top.Section("x", [](Reader& x) {
      double a = 0.0;
      x.Number("a", a, "s", NonNegative());
    });
  });
  EXPECT_EQ(unknown, "r.yaml:3: unknown key 'x.extra'");
}

TEST(YamlReader, TextsReadsAListOfStrings) {
  const YAML::Node root = YAML::Load("o: [a=1, b.c=x]\nbad: [[1]]\n");
  Origin origin;
  origin.file = "t.yaml";
  Reader r(root, "", &origin);
  std::vector<std::string> o;
  r.Texts("o", o);
  EXPECT_EQ(o, (std::vector<std::string>{"a=1", "b.c=x"}));
  EXPECT_EQ(WhereKey(origin, "o"), "t.yaml:1");
  std::vector<std::string> bad;
  EXPECT_EQ(MessageOf<ConfigError>([&] { r.Texts("bad", bad); }),
            "t.yaml:2: bad[0]: expected a string, got a list");
}

TEST(YamlReader, RulesDescribeThemselves) {
  EXPECT_EQ(Describe(Positive(), "m"), "> 0 m");
  EXPECT_EQ(Describe(Closed(-1.0, 2.5), "deg"), "in [-1, 2.5] deg");
  EXPECT_EQ(Describe({0.0, 90.0, true, false}, "deg/s"), "in (0, 90] deg/s");
  EXPECT_FALSE(Satisfies(NonNegative(), std::nan("")));
  EXPECT_TRUE(Satisfies(NonNegative(), 0.0));
}

// ---- LoadYaml: the document's structure, checked before any key is read ---------------------

/// The InputError message LoadYaml gives for `text` as file "d.yaml".
std::string LoadYamlError(const std::string& text, bool require_keys = true) {
  Origin origin;
  origin.file = "d.yaml";
  origin.error = ErrorKind::kInput;
  const std::string message =
      MessageOf<InputError>([&] { (void)LoadYaml(text, origin, require_keys); });
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  return message;
}

TEST(YamlReader, ALongValueIsShownCut) {
  Origin origin;
  origin.file = "c.yaml";
  const YAML::Node root = YAML::Load("a: " + std::string(100000, 'x') + "\n");
  double a = 0.0;
  const std::string m = MessageOf<ConfigError>([&] {
    Reader r(root, "", &origin);
    r.Number("a", a, "m", Positive());
  });
  EXPECT_EQ(m, "c.yaml:1: a: expected a number in m, got '" + std::string(60, 'x') +
                   "...' (100000 characters)");
}

TEST(LoadYaml, AKeyGivenTwiceNamesBothLines) {
  EXPECT_EQ(LoadYamlError("hose:\n  length_m: 25\n  length_m: 30\n"),
            "d.yaml:3: key 'hose.length_m' is given twice (lines 2 and 3)");
}

TEST(LoadYaml, ASectionGivenTwiceNamesBothLines) {
  EXPECT_EQ(LoadYamlError("hose: {length_m: 25}\ndrogue: {}\nhose: {length_m: 30}\n"),
            "d.yaml:3: key 'hose' is given twice (lines 1 and 3)");
}

TEST(LoadYaml, AComplexKeyIsRefusedWithItsLine) {
  EXPECT_EQ(LoadYamlError("hose:\n  ? [a, b]\n  : 1\n"),
            "d.yaml:2: a key in hose is a list: keys must be plain words (YAML complex keys are "
            "not supported)");
}

TEST(LoadYaml, ASyntaxErrorNamesTheFileAndLine) {
  EXPECT_NE(LoadYamlError("a: 1\nb: [1, 2\n").find("d.yaml:"), std::string::npos);
  EXPECT_NE(LoadYamlError("a: 1\nb: [1, 2\n").find("YAML syntax error"), std::string::npos);
}

TEST(LoadYaml, AFileWithoutKeysIsAnError) {
  EXPECT_EQ(LoadYamlError(""), "d.yaml:1: no keys (the file is empty or only comments)");
  EXPECT_EQ(LoadYamlError("# only a comment\n"),
            "d.yaml:1: no keys (the file is empty or only comments)");
  EXPECT_EQ(LoadYamlError("{}\n"), "d.yaml:1: no keys (the file is empty or only comments)");
}

TEST(LoadYaml, TextWithoutKeysIsAcceptedWhenNotRequired) {
  Origin origin;
  origin.file = "d.yaml";
  EXPECT_TRUE(LoadYaml("", origin, false).IsNull());
}

TEST(LoadYaml, AnAliasBombCostsItsTextNotItsExpansion) {
  // nine levels of ten aliases: 1e9 leaves if expanded; each collection is walked once, and the
  // repeated key at the end is still found
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) text += ", " + prev;
    text += "]\n";
  }
  text += "l9: 1\n";
  EXPECT_EQ(LoadYamlError(text), "d.yaml:11: key 'l9' is given twice (lines 10 and 11)");
}

}  // namespace
}  // namespace aar::schema
