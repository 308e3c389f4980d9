// Input files are regular files within a size cap; anything else is an immediate error.
#include "io/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "agtrack/io/config.hpp"
#include "agtrack/io/path_loader.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("agtrack_input_file_" + name);
  fs::remove_all(p);
  return p;
}

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path p = scratch("plain.txt");
  std::ofstream(p) << "abc\n";
  EXPECT_EQ(readInputFile(p.string(), "a test file", 100, InputKind::kData), "abc\n");
  EXPECT_EQ(checkInputFile(p.string(), "a test file", 100, InputKind::kData), 4u);
  fs::remove(p);
}

TEST(InputFile, DirectoriesDevicesPipesAndProcEntriesAreRejected) {
  const fs::path dir = scratch("dir");
  fs::create_directories(dir);
  test::expectThrowWith<DataError>(
      [&] { readInputFile(dir.string(), "a path file", 100, InputKind::kData); },
      {"agtrack_input_file_dir", "not a regular file (a directory)", "a path file"});
  test::expectThrowWith<ConfigError>(
      [] { readInputFile("/dev/zero", "a config file", 100, InputKind::kConfig); },
      {"/dev/zero", "a character device"});
  const fs::path fifo = scratch("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  test::expectThrowWith<DataError>(
      [&] { readInputFile(fifo.string(), "x", 100, InputKind::kData); }, {"a named pipe"});
  test::expectThrowWith<DataError>(
      [] { readInputFile("/proc/self/status", "x", 1 << 20, InputKind::kData); },
      {"/proc/self/status", "size changes while it is read"});
  fs::remove_all(dir);
  fs::remove(fifo);
}

TEST(InputFile, FilesOverTheCapAreRejectedBeforeReading) {
  const fs::path p = scratch("sparse.bin");
  std::ofstream(p).close();
  fs::resize_file(p, std::uintmax_t{1} << 30);  // sparse: costs no disk space
  test::expectThrowWith<DataError>(
      [&] { readInputFile(p.string(), "a text path", kMaxTextPathBytes, InputKind::kData); },
      {"too large for a text path", "1.0 GiB", "at most 64.0 MiB"});
  fs::remove(p);
}

TEST(InputFile, MissingFilesNameThePathAndTheReason) {
  test::expectThrowWith<ConfigError>(
      [] { checkInputFile("/nonexistent/a.ini", "a config file", 100, InputKind::kConfig); },
      {"/nonexistent/a.ini", "cannot open a config file", "No such file"});
}

}  // namespace
}  // namespace agtrack
