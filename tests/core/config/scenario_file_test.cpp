#include "core/config/scenario_file.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/config/input_file.hpp"

namespace aar {
namespace {

const std::string kScenarioDir = std::string(AAR_SOURCE_DIR) + "/config/scenarios";

/// A fresh folder under the build tree for one test's files.
std::filesystem::path Folder(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(AAR_BINARY_DIR) / "scenario_file_test" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The InputError message LoadScenario gives for `path`, checking that it is one line.
std::string LoadScenarioError(const std::string& path) {
  try {
    (void)LoadScenario(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  return "";
}

TEST(ScenarioFile, LoadsAShippedScenario) {
  const Scenario sc = LoadScenario(kScenarioDir + "/approach.yaml");
  EXPECT_EQ(sc.source, kScenarioDir + "/approach.yaml");
  EXPECT_EQ(sc.plan.starts.size(), sc.segments.size() + 1);
}

TEST(ScenarioFile, RefusesAnEmptyFile) {
  const std::filesystem::path file = Folder("empty") / "s.yaml";
  std::ofstream(file) << "\n";
  EXPECT_EQ(LoadScenarioError(file),
            file.string() + ":1: no keys (the file is empty or only comments)");
}

TEST(ScenarioFile, RefusesADirectoryAFifoAndADevice) {
  const std::filesystem::path dir = Folder("special");
  EXPECT_NE(LoadScenarioError(dir).find("not a regular file but a directory"), std::string::npos);
  const std::filesystem::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(LoadScenarioError(fifo).find("not a regular file but a FIFO"), std::string::npos);
  EXPECT_NE(LoadScenarioError("/dev/urandom").find("not a regular file but a device"),
            std::string::npos);
}

TEST(ScenarioFile, RefusesAFileOverTheLimit) {
  const std::filesystem::path file = Folder("big") / "s.yaml";
  std::ofstream(file) << "duration_s: 10\n";
  std::filesystem::resize_file(file, kMaxYamlFileBytes + 1);
  EXPECT_NE(LoadScenarioError(file).find("exceeds the limit of 1 MiB"), std::string::npos);
}

TEST(ScenarioFile, RefusesAKeyGivenTwiceAndAComplexKey) {
  const std::filesystem::path dir = Folder("keys");
  std::ofstream(dir / "twice.yaml") << "duration_s: 10\ntanker: {}\nduration_s: 20\n";
  EXPECT_EQ(LoadScenarioError(dir / "twice.yaml"),
            (dir / "twice.yaml").string() + ":3: key 'duration_s' is given twice (lines 1 and 3)");
  std::ofstream(dir / "complex.yaml") << "duration_s: 10\n? [a, b]\n: 1\n";
  EXPECT_NE(LoadScenarioError(dir / "complex.yaml").find("complex.yaml:2:"), std::string::npos);
}

TEST(ScenarioFile, TextWithoutKeysGivesTheDefaults) {
  const Scenario sc = LoadScenarioFromString("", "s.yaml");
  EXPECT_EQ(sc.duration_s, Scenario{}.duration_s);
}

}  // namespace
}  // namespace aar
