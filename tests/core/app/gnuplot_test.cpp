#include "core/app/gnuplot.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "tests/support/hostile_text.hpp"

namespace aar::cli {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  fs::path dir = fs::path(AAR_BINARY_DIR) / ("gnuplot_test_" + name);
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
  // in a temporary folder of its own (TMPDIR), since tests running beside this one make scripts
  // of their own; gnuplot's error line (its stderr, caught in a file) names the script, which
  // shows that it was made there
  const fs::path tmp = Scratch("failing_tmp");
  const fs::path err = Scratch("failing_err") / "stderr.txt";
  const char* old_tmp = std::getenv("TMPDIR");
  const std::string saved_tmp = old_tmp != nullptr ? old_tmp : "";
  ASSERT_EQ(setenv("TMPDIR", tmp.c_str(), 1), 0);
  std::fflush(stderr);
  const int saved_err = dup(STDERR_FILENO);
  const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(saved_err, 0);
  ASSERT_GE(err_fd, 0);
  dup2(err_fd, STDERR_FILENO);
  close(err_fd);
  bool threw = false;
  try {
    RunGnuplot("this is not gnuplot\n", {});
  } catch (const std::runtime_error&) {
    threw = true;
  }
  std::fflush(stderr);
  dup2(saved_err, STDERR_FILENO);
  close(saved_err);
  if (old_tmp != nullptr) {
    setenv("TMPDIR", saved_tmp.c_str(), 1);
  } else {
    unsetenv("TMPDIR");
  }
  EXPECT_TRUE(threw);
  std::ifstream in(err);
  const std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(said.find((tmp / "aar_gp_").string()), std::string::npos) << said;
  EXPECT_TRUE(fs::is_empty(tmp)) << "the script was left in " << tmp;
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
