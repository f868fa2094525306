#include "core/config/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "tests/support/test_files.hpp"

namespace aar {
namespace {

/// A fresh folder under the build tree for one test's files.
std::filesystem::path Folder(const std::string& name) {
  return test::FreshFolder("input_file_test", name);
}

/// Expects ReadInputFile to throw an InputError of one line containing every fragment.
void ExpectRefused(const std::string& path, std::size_t limit,
                   const std::vector<std::string>& fragments) {
  const std::string message =
      test::OneLineError<InputError>([&] { (void)ReadInputFile(path, "test file", limit); }, path);
  for (const auto& f : fragments) {
    EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
  }
}

TEST(ReadInputFile, ReadsARegularFileWhole) {
  const std::filesystem::path file = Folder("regular") / "a.txt";
  const std::string text = "hose:\n  length_m: 25\n";
  std::ofstream(file) << text;
  EXPECT_EQ(ReadInputFile(file, "test file", text.size()), text);
}

TEST(ReadInputFile, RefusesAFileOneByteOverTheLimit) {
  const std::filesystem::path file = Folder("over") / "a.txt";
  std::ofstream(file) << "12345";
  ExpectRefused(file, 4, {file.string() + ":", "test file of 5 bytes", "limit of 4 bytes"});
}

TEST(ReadInputFile, RefusesALargeSparseFileByItsSizeWithoutReadingIt) {
  // 4 GiB of holes: refused from its size alone, nothing read or allocated
  const std::filesystem::path file = Folder("sparse") / "big.yaml";
  std::ofstream(file).close();
  std::filesystem::resize_file(file, std::uintmax_t{4} << 30);
  ExpectRefused(file, kMaxYamlFileBytes, {"4294967296 bytes", "limit of 1 MiB"});
  std::filesystem::remove(file);
}

TEST(ReadInputFile, RefusesAFifoWithoutWaitingForAWriter) {
  const std::filesystem::path fifo = Folder("fifo") / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(fifo, kMaxYamlFileBytes, {"not a regular file but a FIFO", "a test file"});
}

TEST(ReadInputFile, RefusesADevice) {
  ExpectRefused("/dev/zero", kMaxFlowTableFileBytes,
                {"/dev/zero: not a regular file but a device"});
}

TEST(ReadInputFile, RefusesADirectory) {
  const std::filesystem::path dir = Folder("dir");
  ExpectRefused(dir, kMaxYamlFileBytes, {"not a regular file but a directory"});
}

TEST(ReadInputFile, NamesAMissingFile) {
  ExpectRefused("/nonexistent/x.yaml", kMaxYamlFileBytes,
                {"/nonexistent/x.yaml: cannot open test file"});
}

}  // namespace
}  // namespace aar
