#include <gtest/gtest.h>

#include <sstream>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"

using namespace mlei;

namespace {

const std::string kFixture = std::string(MLEI_SHARED_DIR) + "/fixtures/ite_nature2015_archive0.dat";

// As pandas writes pyribs' data frame: its unnamed row index first, a threshold column among them.
const std::string kPandasCsv =
    ",index,objective,measures_0,measures_1,threshold,solution_0,solution_1\n"
    "0,7,1.5,0.3,0.9,0.0,0.1,0.2\n"
    "1,0,-2,0.05,0.1,0.0,0.3,0.4\n";

io::MapReadOptions pyribs_grid(int bins) {
  io::MapReadOptions o;
  o.archive.bins = bins;
  o.archive.binning = qd::Binning::kFloor;  // pyribs' GridArchive
  return o;
}

qd::GridArchive from_csv(const std::string& text, const io::MapReadOptions& o, io::MapReadReport* r = nullptr) {
  std::istringstream in(text);
  return io::read_pyribs_csv(in, "a.csv", o, r);
}

std::string error_of(const std::string& text, const io::MapReadOptions& o) {
  try {
    from_csv(text, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(PyribsCsv, ReadsWhatPandasWrites) {
  io::MapReadReport report;
  const qd::GridArchive a = from_csv(kPandasCsv, pyribs_grid(4), &report);
  EXPECT_EQ(report.format, io::MapFormat::kPyribsCsv);
  EXPECT_EQ(report.lines, 2u);
  EXPECT_EQ(report.reward_column, 3);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.dims(), 2);
  EXPECT_EQ(a.genome_size(), 2);
  ASSERT_NE(a.at(7), nullptr);
  EXPECT_EQ(a.at(7)->reward, 1.5);
  EXPECT_EQ(a.at(7)->genome[1], 0.2);
  ASSERT_NE(a.at(0), nullptr);
  EXPECT_EQ(a.at(0)->reward, -2.0);
  // Recognised by its header, whatever the file is called.
  EXPECT_EQ(io::format_from_content(kPandasCsv), io::MapFormat::kPyribsCsv);
  EXPECT_TRUE(io::read_map(kPandasCsv, "x.txt", io::MapFormat::kText, pyribs_grid(4)) == a);
}

TEST(PyribsCsv, WriteThenReadIsBitIdentical) {
  const qd::GridArchive a = io::load_map(kFixture);
  std::ostringstream out;
  io::write_pyribs_csv(out, a);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')).substr(0, 36), "index,objective,measures_0,measures_");
  io::MapReadOptions o;  // the fixture's grid: 5 bins, round binning
  EXPECT_TRUE(io::testing::bit_identical(from_csv(out.str(), o), a));
}

TEST(PyribsCsv, AGridThatDisagreesWithTheIndexIsRefused) {
  const std::string what = error_of(kPandasCsv, pyribs_grid(5));
  EXPECT_NE(what.find("a.csv:2: index 7 but the measures fall in cell"), std::string::npos) << what;
  EXPECT_NE(what.find("pyribs' GridArchive bins by floor"), std::string::npos) << what;
}

TEST(PyribsCsv, MalformedFilesNameTheLine) {
  const io::MapReadOptions o = pyribs_grid(4);
  EXPECT_NE(error_of("", o).find("a.csv: empty file"), std::string::npos);
  EXPECT_NE(error_of("index,measures_0,solution_0\n0,0.1,0.5\n", o).find("no column 'objective'"), std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,measures_2,solution_0\n1,0.1,0.2,0.5\n", o).find("without measures_1"),
            std::string::npos);
  // A column number too long for any integer (the fuzzer's find) is a column without its predecessors.
  EXPECT_NE(error_of("objective,measures_0,solution_0" + std::string(70, '3') + "\n1,0.1,0.5\n", o)
                .find("without solution_0"),
            std::string::npos);
  EXPECT_NE(error_of("objective,measures_0\n1,0.1\n", o).find("no column solution_0"), std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,solution_0\n1,0.1\n", o).find("a.csv:2: 2 fields, the header has 3"),
            std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,solution_0\nnan,0.1,0.5\n", o).find("a.csv:2:"), std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,solution_0\n1,1.5,0.5\n", o).find("outside the descriptor range"),
            std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,solution_0\n", o).find("no elite line"), std::string::npos);
  EXPECT_NE(error_of("objective,measures_0,solution_0\n1,0.1,0.5\n2,0.11,0.5\n", o).find("1 of 2 elites"),
            std::string::npos);
}
