#include "core/app/gnuplot.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "tests/support/hostile_text.hpp"

namespace aar::cli {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(AAR_BINARY_DIR) / ("gnuplot_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

constexpr const char* kTitledPlot =
    "set terminal pngcairo size 200,150\nset output ARG1\nset title ARG2 noenhanced\n"
    "plot x title ARG2 noenhanced\nset output\n";

TEST(RefuseControlCharacters, RefusesEveryControlByteAndKeepsQuotesAndUtf8) {
  for (const char c : {'\n', '\r', '\t', '\0', '\x1b', '\x7f'}) {
    const std::string text = std::string("ab") + c + "cd";
    try {
      RefuseControlCharacters("--title", text);
      ADD_FAILURE() << "accepted byte " << static_cast<int>(c);
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--title"), std::string::npos) << what;
      EXPECT_NE(what.find("offset 2"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
  }
  EXPECT_NO_THROW(RefuseControlCharacters("--title", "it's \"quoted\" `x` $(y) Δv ∝ √"));
}

TEST(RunGnuplot, HostileTitlesAndPathsAreTakenVerbatimAndRunNothing) {
  const fs::path dir = Scratch("hostile");
  const fs::path marker = dir / "MARKER";
  int k = 0;
  for (const std::string& text : test::HostileTexts(marker)) {
    // the text as a title and as part of the output file's name
    const fs::path png = dir / ("plot" + std::to_string(k++) + text + ".png");
    fs::create_directories(png.parent_path());  // the text's own slashes make folders
    ASSERT_NO_THROW(RunGnuplot(kTitledPlot, {{"--out", png.string()}, {"title", text}})) << text;
    EXPECT_TRUE(fs::exists(png)) << "not written verbatim: " << png;
    EXPECT_FALSE(fs::exists(marker)) << "ran a command from: " << text;
  }
}

TEST(RunGnuplot, ControlCharactersAreRefusedBeforeGnuplotRuns) {
  const fs::path dir = Scratch("control");
  const fs::path marker = dir / "MARKER";
  for (const std::string& text : test::ControlTexts(marker)) {
    EXPECT_THROW(RunGnuplot(kTitledPlot, {{"--out", (dir / "a.png").string()}, {"title", text}}),
                 InputError);
    EXPECT_THROW(RunGnuplot(kTitledPlot, {{"--out", (dir / text).string()}, {"title", "t"}}),
                 InputError);
    EXPECT_FALSE(fs::exists(dir / "a.png"));
    EXPECT_FALSE(fs::exists(marker)) << "ran a command from: " << text;
  }
}

TEST(RunGnuplot, AFailingScriptIsAnErrorAndItsTemporaryFileGoes) {
  const auto count_scripts = [] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
      if (e.path().filename().string().rfind("aar_gp_", 0) == 0) ++n;
    }
    return n;
  };
  const int before = count_scripts();
  EXPECT_THROW(RunGnuplot("this is not gnuplot\n", {}), std::runtime_error);
  EXPECT_EQ(count_scripts(), before);
}

TEST(RunProgram, PassesArgumentsWithoutAShell) {
  const fs::path dir = Scratch("argv");
  const fs::path marker = dir / "MARKER";
  const fs::path out = dir / "out.txt";
  std::FILE* f = std::fopen(out.c_str(), "w");
  ASSERT_NE(f, nullptr);
  const std::string text = "$(touch " + marker.string() + ")";
  EXPECT_EQ(RunProgram({"echo", text}, fileno(f)), 0);
  std::fclose(f);
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, text);
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_EQ(RunProgram({"false"}, STDOUT_FILENO), 1);
  EXPECT_EQ(RunProgram({"/nonexistent/program"}, STDOUT_FILENO), -1);
}

}  // namespace
}  // namespace aar::cli
