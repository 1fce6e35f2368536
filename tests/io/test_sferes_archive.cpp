#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"

using namespace mlei;

namespace {

const std::filesystem::path kFixture = std::filesystem::path(MLEI_SHARED_DIR) / "fixtures/ite_nature2015_archive0.dat";

qd::GridArchive from_sferes(const std::string& text, io::MapReadOptions o = {}, io::MapReadReport* r = nullptr) {
  std::istringstream in(text);
  return io::read_sferes_archive(in, "a.dat", o, r);
}

std::string error_of(const std::string& text, io::MapReadOptions o = {}) {
  try {
    from_sferes(text, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SferesArchive, ImportsTheIteFixtureWithoutBeingToldItsSizes) {
  io::MapReadReport report;
  qd::GridArchive a = io::load_map(kFixture, {}, &report);
  EXPECT_EQ(report.format, io::MapFormat::kSferes);
  EXPECT_EQ(report.lines, 13161u);
  EXPECT_EQ(report.merged, 0u);  // Round binning gives each line its own cell
  EXPECT_EQ(report.descriptor_dims, 6);
  EXPECT_EQ(report.genome_size, 36);
  EXPECT_NE(report.descriptor_dims_rule.find("column 7"), std::string::npos);
  EXPECT_EQ(a.size(), 13161u);
  EXPECT_EQ(a.dims(), 6);
  EXPECT_EQ(a.genome_size(), 36);
  EXPECT_EQ(a.cells(), 15625u);
  EXPECT_EQ(a.shape().binning, qd::Binning::kRound);
  double lo = 1e9, hi = -1e9, gmin = 1e9, gmax = -1e9;
  for (const qd::Elite* e : a.elites()) {
    lo = std::min(lo, e->reward);
    hi = std::max(hi, e->reward);
    gmin = std::min(gmin, e->genome.minCoeff());
    gmax = std::max(gmax, e->genome.maxCoeff());
  }
  EXPECT_EQ(lo, -0.43);
  EXPECT_EQ(hi, 2.13);
  EXPECT_GE(gmin, 0.0);
  EXPECT_LE(gmax, 1.0);
  // The first line of the file, found again by its descriptor.
  Vector d(6);
  d << 0.11, 0.07, 0.04, 0.05, 0.07, 0.08;
  const qd::Elite* first = a.at(a.cell_of(d));
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->reward, 1.33);
  EXPECT_EQ(first->genome[0], 1.0);
  EXPECT_EQ(first->genome[2], 0.65);
  EXPECT_EQ(first->genome[35], 0.0);
}

TEST(SferesArchive, FloorBinningMergesCollidingLines) {
  io::MapReadOptions o;
  o.sferes.binning = qd::Binning::kFloor;
  io::MapReadReport report;
  qd::GridArchive a = io::load_map(kFixture, o, &report);
  EXPECT_GT(report.merged, 0u);
  EXPECT_EQ(a.size() + report.merged, 13161u);
}

TEST(SferesArchive, ExportThenImportRoundTrips) {
  qd::GridArchive a = io::load_map(kFixture);
  std::ostringstream out;
  io::write_sferes_archive(out, a);
  io::MapReadReport report;
  qd::GridArchive b = from_sferes(out.str(), {}, &report);
  EXPECT_TRUE(io::testing::bit_identical(a, b));
  EXPECT_EQ(report.descriptor_dims, 6);
}

TEST(SferesArchive, KeepsTheBetterOfTwoLinesInOneCell) {
  io::MapReadReport report;
  qd::GridArchive a = from_sferes("0.1 0.2 3.5 0.5 0.5\n0.11 0.19 4.5 0.25 0.75\n0.12 0.2 1.5 0 0\n", {}, &report);
  EXPECT_EQ(report.merged, 2u);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.elites()[0]->reward, 4.5);
  EXPECT_EQ(a.elites()[0]->genome[0], 0.25);
}

TEST(SferesArchive, ExplicitDescriptorDimsOverridesTheInference) {
  // Every value in [0, 1]: the reward column cannot be inferred.
  std::string text = "0.1 0.9 0.5 0.5 0.5\n0.9 0.1 0.4 0.5 0.5\n";
  EXPECT_NE(error_of(text).find("every value is in [0, 1]"), std::string::npos);
  io::MapReadOptions o;
  o.sferes.descriptor_dims = 2;
  io::MapReadReport report;
  qd::GridArchive a = from_sferes(text, o, &report);
  EXPECT_EQ(a.dims(), 2);
  EXPECT_EQ(a.genome_size(), 2);
  EXPECT_EQ(report.descriptor_dims_rule, "given");
  o.sferes.descriptor_dims = 4;  // leaves no gene
  EXPECT_NE(error_of(text, o).find("too few"), std::string::npos);
}

TEST(SferesArchive, MalformedFilesNameTheLine) {
  EXPECT_NE(error_of("").find("a.dat: empty file"), std::string::npos);
  EXPECT_NE(error_of("\n  \n").find("a.dat: empty file"), std::string::npos);
  EXPECT_NE(error_of("0.1 2 0.5\n0.2 3 0.5 0.1\n").find("a.dat:2: 4 values, the first line has 3"), std::string::npos);
  EXPECT_NE(error_of("0.1 2 0.5\n0.2 x 0.5\n").find("a.dat:2: value 'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("0.1 2 0.5\n\n0.2 nan 0.5\n").find("a.dat:3: value 'nan' is not finite"), std::string::npos);
  EXPECT_NE(error_of("0.1 2 0.5\n0.2 1e999 0.5\n").find("a.dat:2:"), std::string::npos);
  EXPECT_NE(error_of("0.1 2\n").find("a.dat:1: 2 values"), std::string::npos);
  EXPECT_NE(error_of("0.1 2 3\n").find("columns 2, 3"), std::string::npos);
  io::MapReadOptions o;
  o.sferes.descriptor_dims = 1;
  EXPECT_NE(error_of("0.1 2 0.5\n1.5 3 0.5\n", o).find("a.dat:2: descriptor value 1.5"), std::string::npos);
  o.sferes.descriptor_dims = 20;
  std::string wide;
  for (int i = 0; i < 22; ++i) wide += "0.5 ";
  EXPECT_NE(error_of(wide, o).find("refusing to allocate"), std::string::npos);
}
