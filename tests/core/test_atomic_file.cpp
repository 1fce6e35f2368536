#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mlei/core/atomic_file.hpp"

using namespace mlei;
namespace fs = std::filesystem;

static std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  fs::path dir = fs::temp_directory_path() / "mlei_test_atomic";
  fs::remove_all(dir);
  write_file_atomically(dir / "a.txt", "first");
  write_file_atomically(dir / "a.txt", "second");
  EXPECT_EQ(read_all(dir / "a.txt"), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, KeepsPreviousFileWhenWriterThrows) {
  fs::path dir = fs::temp_directory_path() / "mlei_test_atomic2";
  fs::remove_all(dir);
  write_file_atomically(dir / "a.txt", "kept");
  EXPECT_THROW(write_file_atomically(dir / "a.txt", [](std::ostream&) { throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_EQ(read_all(dir / "a.txt"), "kept");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}
