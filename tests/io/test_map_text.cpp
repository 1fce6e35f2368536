#include <gtest/gtest.h>

#include <sstream>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/text_numbers.hpp"

using namespace mlei;
using mlei::io::testing::bit_identical;
using mlei::io::testing::sample_archive;

namespace {

std::string to_text(const qd::GridArchive& a) {
  std::ostringstream out;
  io::write_map_text(out, a);
  return out.str();
}

qd::GridArchive from_text(const std::string& text, const io::MapReadOptions& o = {}) {
  std::istringstream in(text);
  return io::read_map_text(in, "m.txt", o);
}

std::string error_of(const std::string& text, const io::MapReadOptions& o = {}) {
  try {
    from_text(text, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A 2-D map, 2 x 3 bins over [0, 1], round binning, genome 2, one elite in cell (1, 2) = 5.
const std::string kSmall =
    "mlei-map-text 1\n"
    "dims: 2\n"
    "bins: 2 3\n"
    "lower: 0 0\n"
    "upper: 1 1\n"
    "binning: round\n"
    "genome_size: 2\n"
    "elites: 1\n"
    "# cell, descriptor (2), reward, genome (2)\n"
    "5 0.9 1 -2.5 0.25 0.75\n";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST(MapText, RoundTripsBitIdentical) {
  for (auto binning : {qd::Binning::kFloor, qd::Binning::kRound}) {
    qd::GridArchive a = sample_archive(4, 3, 3, binning, 11, 60);
    std::string text = to_text(a);
    qd::GridArchive b = from_text(text);
    EXPECT_TRUE(bit_identical(a, b));
    EXPECT_EQ(to_text(b), text);
  }
}

TEST(MapText, WritesTheDocumentedLayout) {
  qd::CellLayout shape{{2, 3}, Vector::Zero(2), Vector::Ones(2), qd::Binning::kRound, {}};
  qd::GridArchive a(shape, 2);
  Vector d(2), g(2);
  d << 0.9, 1.0;
  g << 0.25, 0.75;
  a.insert(d, -2.5, g);
  EXPECT_EQ(to_text(a), kSmall);
  EXPECT_TRUE(from_text(kSmall) == a);
}

TEST(MapText, MalformedFilesNameTheLine) {
  EXPECT_NE(error_of("").find("m.txt: empty file"), std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "mlei-map-text 1", "mlei-map-txt 1")).find("m.txt:1: not an mlei text map"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kSmall, "mlei-map-text 1", "mlei-map-text 7")).find("m.txt:1: unsupported text map version 7"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "bins: 2 3", "bins: 2")).find("m.txt:3: 'bins:' has 1 values, expected 2"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "bins: 2 3", "bins: 2 x")).find("m.txt:3: bin count 'x'"), std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "bins: 2 3", "bins: 0 3")).find("needs at least 1"), std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "dims: 2", "dims: 0")).find("m.txt:2: dims must be at least 1"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "upper: 1 1", "upper: 1 0")).find("range of dimension 1 is empty"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "lower: 0 0", "lower: 0 nan")).find("m.txt:4: lower bound 'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "binning: round", "binning: ceil"))
                .find("m.txt:6: unknown binning 'ceil' (expected floor or round)"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kSmall, "genome_size: 2", "genomes: 2")).find("m.txt:7: expected the header line 'genome_size"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "elites: 1", "elites: 2")).find("m.txt:10: the file ends after 1 elites"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "elites: 1", "elites: 7")).find("m.txt:8: elites 7 is larger than 6"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "elites: 1", "elites: 0")).find("m.txt:10: more elite lines"), std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "-2.5", "-2.5x")).find("m.txt:10: reward '-2.5x' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "-2.5", "NaN")).find("m.txt:10: reward 'NaN' is not finite"), std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, " 0.75\n", "\n")).find("m.txt:10: 5 values, an elite line has 6"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "5 0.9", "4 0.9")).find("m.txt:10: the descriptor falls in cell 5"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "5 0.9", "6 0.9")).find("m.txt:10: cell 6 is larger than 5"), std::string::npos);
  EXPECT_NE(
      error_of(replace(kSmall, "elites: 1", "elites: 2") + "5 0.9 1 -2 0 0\n").find("m.txt:11: cell 5 appears twice"),
      std::string::npos);
  EXPECT_NE(error_of(kSmall.substr(0, 40)).find("m.txt:"), std::string::npos);
}

TEST(MapText, AbsurdSizesAreRefusedBeforeAllocating) {
  EXPECT_NE(error_of(replace(kSmall, "bins: 2 3", "bins: 1000000 1000000")).find("refusing to allocate"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kSmall, "genome_size: 2", "genome_size: 99999999999")).find("genome_size 99999999999 is larger"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kSmall, "dims: 2", "dims: 100000")).find("dims 100000 is larger than 64"),
            std::string::npos);
}

TEST(MapText, EveryTruncationIsAnErrorOrAShorterValidMap) {
  // Cutting inside the last number can leave a valid shorter number; anything else must be refused.
  for (std::size_t n = 0; n + 1 < kSmall.size(); ++n) {
    std::string e = error_of(kSmall.substr(0, n));
    if (n < kSmall.size() - 6) {
      EXPECT_NE(e, "(no error)") << n;
    }
    if (e != "(no error)") {
      EXPECT_EQ(e.rfind("m.txt", 0), 0u) << e;
    }
  }
}

TEST(TextNumbers, ParseFiniteNumbersAcrossLinesAndNamesTheBadOne) {
  using io::detail::parse_finite_numbers;
  EXPECT_EQ(parse_finite_numbers(" 0.5\t-1e-3\n+2 \r\n3\n", "gait.txt", "number"),
            (std::vector<double>{0.5, -1e-3, 2, 3}));
  EXPECT_TRUE(parse_finite_numbers("  \n ", "x", "number").empty());
  auto message = [](const std::string& text) {
    try {
      parse_finite_numbers(text, "--params", "number");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("0.5 abc"), "--params: number 2, 'abc', is not a number");
  EXPECT_EQ(message("nan"), "--params: number 1, 'nan', is not finite");
  EXPECT_EQ(message("1 2\n1e999"), "--params: number 3, '1e999', is out of the range of a double");
  EXPECT_EQ(message("0.5,0.2"), "--params: number 1, '0.5,0.2', is not a number");
}
