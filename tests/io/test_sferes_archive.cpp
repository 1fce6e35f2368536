#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  EXPECT_NE(report.layout_rule.find("column 7"), std::string::npos);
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

// Floor binning does not fit the fixture (Sferes2 rounds): lines collide, and that many collisions
// are refused unless allowed.
TEST(SferesArchive, FloorBinningMergesCollidingLinesOnlyWhenAllowed) {
  io::MapReadOptions o;
  o.archive.binning = qd::Binning::kFloor;
  try {
    io::load_map(kFixture, o);
    FAIL() << "a floor-binned read of a round-binned archive was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lines ("), std::string::npos) << what;
    EXPECT_NE(what.find("ArchiveImportOptions::max_merged_fraction"), std::string::npos) << what;
  }
  o.archive.max_merged_fraction = 1.0;
  io::MapReadReport report;
  qd::GridArchive a = io::load_map(kFixture, o, &report);
  EXPECT_GT(report.merged, 132u);  // over 1 % of the 13161 lines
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
  io::MapReadOptions o;
  o.archive.max_merged_fraction = 1.0;
  qd::GridArchive a = from_sferes("0.1 0.2 3.5 0.5 0.5\n0.11 0.19 4.5 0.25 0.75\n0.12 0.2 1.5 0 0\n", o, &report);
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
  o.archive.descriptor_dims = 2;
  io::MapReadReport report;
  qd::GridArchive a = from_sferes(text, o, &report);
  EXPECT_EQ(a.dims(), 2);
  EXPECT_EQ(a.genome_size(), 2);
  EXPECT_EQ(report.layout_rule.rfind("given", 0), 0u) << report.layout_rule;
  EXPECT_EQ(report.reward_column, 3);
  o.archive.descriptor_dims = 4;  // leaves no gene
  EXPECT_NE(error_of(text, o).find("too few"), std::string::npos);
}

namespace {
// The fixture's lines with the reward (column 7) moved to the front: "reward descriptor genes".
std::string fitness_first_fixture() {
  std::ifstream in(kFixture);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::vector<std::string> v;
    for (std::string f; fields >> f;) v.push_back(f);
    out << v[6];
    for (std::size_t c = 0; c < v.size(); ++c)
      if (c != 6) out << ' ' << v[c];
    out << '\n';
  }
  return out.str();
}
}  // namespace

TEST(SferesArchive, FitnessFirstLinesGiveTheSameMap) {
  const qd::GridArchive expected = io::load_map(kFixture);
  const std::string text = fitness_first_fixture();
  // Detected: column 1 is the only one outside [0, 1]; the descriptor's size must be given.
  const std::string undecided = error_of(text);
  EXPECT_NE(undecided.find("the reward comes first"), std::string::npos) << undecided;
  EXPECT_NE(undecided.find("ArchiveImportOptions::descriptor_dims"), std::string::npos) << undecided;
  io::MapReadOptions o;
  o.archive.descriptor_dims = 6;
  io::MapReadReport report;
  EXPECT_TRUE(io::testing::bit_identical(from_sferes(text, o, &report), expected));
  EXPECT_EQ(report.reward_column, 1);
  EXPECT_NE(report.layout_rule.find("detected"), std::string::npos) << report.layout_rule;
  o.archive.reward_column = 1;  // or said outright
  EXPECT_TRUE(io::testing::bit_identical(from_sferes(text, o, &report), expected));
  EXPECT_EQ(report.layout_rule.rfind("given", 0), 0u) << report.layout_rule;
}

// The layout a user reported: "fitness d0 d1 genes" with negative fitnesses, read with a range
// wide enough for the fitness. That used to exit 0, with the fitness read as the first descriptor
// value and most lines merged. Now the fitness is found in column 1, and the range, too wide for
// the descriptor, squeezes it into one bin: refused for its collisions. The right range reads it.
TEST(SferesArchive, AWideRangeDoesNotTurnTheFitnessIntoADescriptor) {
  const std::string text = "-150 0.1 0.9 0.5 0.5\n-20 0.9 0.1 0.4 0.5\n-75 0.5 0.5 0.3 0.2\n";
  io::MapReadOptions o;
  o.archive.descriptor_dims = 2;
  o.archive.lower = -200;
  o.archive.upper = 1;
  EXPECT_NE(error_of(text, o).find("2 of 3 lines"), std::string::npos);
  o.archive.lower = 0;
  io::MapReadReport report;
  const qd::GridArchive a = from_sferes(text, o, &report);
  EXPECT_EQ(report.reward_column, 1);
  ASSERT_EQ(a.size(), 3u);
  std::vector<double> rewards;
  for (const qd::Elite* e : a.elites()) rewards.push_back(e->reward);
  std::sort(rewards.begin(), rewards.end());
  EXPECT_EQ(rewards, (std::vector<double>{-150, -75, -20}));
}

TEST(SferesArchive, ADescriptorSizeThatContradictsTheFileIsRefused) {
  io::MapReadOptions o;
  o.archive.descriptor_dims = 3;  // the fixture's reward is column 7, after 6 descriptor values
  std::ifstream in(kFixture);
  std::stringstream text;
  text << in.rdbuf();
  const std::string what = error_of(text.str(), o);
  EXPECT_NE(what.find("descriptor_dims 3 puts the reward in column 4, but column 7 is the only one"),
            std::string::npos)
      << what;
  o.archive.descriptor_dims = 2;
  o.archive.reward_column = 7;
  EXPECT_NE(error_of(text.str(), o).find("disagree"), std::string::npos);
}

// A 2-D archive read on a grid too coarse for it: most lines collide, which says the grid is wrong.
TEST(SferesArchive, ManyCollisionsAreRefusedWithTheirCount) {
  std::ostringstream text;
  for (int i = 0; i < 100; ++i) text << (i % 10) / 10.0 << ' ' << (i / 10) / 10.0 << ' ' << 2.0 + i << " 0.5\n";
  io::MapReadOptions o;
  o.archive.bins = 2;
  const std::string what = error_of(text.str(), o);
  EXPECT_NE(what.find("96 of 100 lines (96.0 %)"), std::string::npos) << what;
  o.archive.bins = 10;
  o.archive.binning = qd::Binning::kFloor;
  EXPECT_EQ(from_sferes(text.str(), o).size(), 100u);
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
  o.archive.descriptor_dims = 1;
  EXPECT_NE(error_of("0.1 2 0.5\n1.5 3 0.5\n", o).find("a.dat:2: descriptor value 1.5"), std::string::npos);
  o.archive.descriptor_dims = 20;
  std::string wide;
  for (int i = 0; i < 22; ++i) wide += "0.5 ";
  EXPECT_NE(error_of(wide, o).find("refusing to allocate"), std::string::npos);
}
