#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"

using namespace mlei;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("mlei_test_map_file_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string load_error(const fs::path& p) {
  try {
    io::load_map(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(MapFile, SavesByExtensionAndLoadsBack) {
  fs::path dir = temp_dir("ext");
  qd::GridArchive a = io::testing::sample_archive(2, 5, 3, qd::Binning::kRound, 2);
  // Sferes files keep no shape: give it one the importer's defaults reproduce.
  qd::GridArchive sferes_like(qd::CellLayout::uniform(2, 5, qd::Binning::kRound), 3);
  for (const qd::Elite* e : a.elites()) {
    Vector d = e->descriptor;
    d[0] = 0.5;  // into [0, 1]
    sferes_like.insert(d, e->reward + 5.0, e->genome);  // rewards above 1 name the reward column
  }
  struct Case {
    std::string name;
    io::MapFormat format;
    const qd::GridArchive* archive;
  };
  for (const Case& c : {Case{"m.bin", io::MapFormat::kBinary, &a}, Case{"m.txt", io::MapFormat::kText, &a},
                        Case{"m.map", io::MapFormat::kText, &a}, Case{"archive_1.dat", io::MapFormat::kSferes, &sferes_like}}) {
    fs::path p = dir / c.name;
    io::save_map(p, *c.archive);
    io::MapReadReport report;
    qd::GridArchive b = io::load_map(p, {}, &report);
    EXPECT_EQ(report.format, c.format) << c.name;
    EXPECT_TRUE(io::testing::bit_identical(*c.archive, b)) << c.name;
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  fs::remove_all(dir);
}

TEST(MapFile, ContentWinsOverTheExtension) {
  fs::path dir = temp_dir("magic");
  qd::GridArchive a = io::testing::sample_archive(3, 2, 2, qd::Binning::kFloor, 4);
  io::save_map(dir / "really_binary.dat", a, io::MapFormat::kBinary);
  io::save_map(dir / "really_text.bin", a, io::MapFormat::kText);
  io::MapReadReport r;
  EXPECT_TRUE(io::load_map(dir / "really_binary.dat", {}, &r) == a);
  EXPECT_EQ(r.format, io::MapFormat::kBinary);
  EXPECT_TRUE(io::load_map(dir / "really_text.bin", {}, &r) == a);
  EXPECT_EQ(r.format, io::MapFormat::kText);
  // No magic and a .bin name: the binary reader says why.
  write(dir / "junk.bin", "hello");
  EXPECT_NE(load_error(dir / "junk.bin").find("junk.bin: byte 0: not an mlei binary map"), std::string::npos);
  // No magic, no known extension: read as a Sferes archive.
  write(dir / "noext", "0.5 3 0.5\n");
  EXPECT_EQ(io::load_map(dir / "noext", {}, &r).size(), 1u);
  EXPECT_EQ(r.format, io::MapFormat::kSferes);
  fs::remove_all(dir);
}

TEST(MapFile, BadPathsAndNamesAreInputErrors) {
  fs::path dir = temp_dir("bad");
  qd::GridArchive a = io::testing::sample_archive(1, 3, 1, qd::Binning::kFloor, 1);
  EXPECT_THROW(io::save_map(dir / "m.png", a), InputError);
  EXPECT_NE(load_error(dir / "missing.bin").find("cannot open map file"), std::string::npos);
  write(dir / "empty.txt", "");
  EXPECT_NE(load_error(dir / "empty.txt").find("empty.txt: empty file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(MapFile, FormatNamesAndExtensions) {
  EXPECT_EQ(io::format_from_extension("a/b.BIN"), io::MapFormat::kBinary);
  EXPECT_EQ(io::format_from_extension("x.map"), io::MapFormat::kText);
  EXPECT_EQ(io::format_from_extension("archive_1000.dat"), io::MapFormat::kSferes);
  EXPECT_EQ(io::format_from_extension("x.csv"), io::MapFormat::kPyribsCsv);
  EXPECT_EQ(io::format_from_extension("x.json"), std::nullopt);
  EXPECT_EQ(io::to_string(io::MapFormat::kSferes), "sferes");
  EXPECT_EQ(io::to_string(io::MapFormat::kPyribsCsv), "pyribs-csv");
}
