// CVT maps (cells = the Voronoi cells of centroids): the nearest-centroid rule, both mlei formats
// round-trip, the pymap_elites / Sferes2 / pyribs imports with a centroids file, and the errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/text_numbers.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/qd/map_priors.hpp"

using namespace mlei;
using mlei::io::testing::bit_identical;

namespace {

// K centroids drawn in [lower, upper] = [-1, 3] x [0, 0.5] (unequal ranges, so the normalisation shows).
qd::CellLayout random_cvt(int k, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector lower(2), upper(2);
  lower << -1, 0;
  upper << 3, 0.5;
  Matrix c(2, k);
  for (int j = 0; j < k; ++j)
    for (int d = 0; d < 2; ++d) c(d, j) = lower[d] + u(gen) * (upper[d] - lower[d]);
  return qd::CellLayout::cvt(c, lower, upper);
}

qd::GridArchive cvt_archive(int k, int insertions, unsigned seed) {
  const qd::CellLayout shape = random_cvt(k, seed);
  qd::GridArchive a(shape, 3);
  std::mt19937_64 gen(seed + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < insertions; ++i) {
    Vector d(2), g(3);
    for (int j = 0; j < 2; ++j) d[j] = shape.lower[j] + u(gen) * (shape.upper[j] - shape.lower[j]);
    for (int j = 0; j < 3; ++j) g[j] = u(gen);
    if (i == 0) g[0] = std::numeric_limits<double>::denorm_min();
    a.insert(d, std::log(u(gen)) * 2.3, g);
  }
  return a;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CvtShape, ADescriptorsCellIsItsNearestCentroidInTheNormalisedSpace) {
  const qd::CellLayout shape = random_cvt(40, 1);
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-0.2, 1.2);  // some outside the range: clamped first
  for (int i = 0; i < 500; ++i) {
    Vector x(2);
    x << -1 + 4 * u(gen), 0.5 * u(gen);
    Vector clamped = x.cwiseMax(shape.lower).cwiseMin(shape.upper);
    std::size_t expected = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 40; ++k) {
      const double d2 = std::pow((shape.centroids(0, k) - clamped[0]) / 4.0, 2) +
                        std::pow((shape.centroids(1, k) - clamped[1]) / 0.5, 2);
      if (d2 < best) best = d2, expected = static_cast<std::size_t>(k);
    }
    ASSERT_EQ(shape.cell_of(x), expected) << i;
  }
  EXPECT_EQ(shape.cells(), 40u);
  EXPECT_EQ(shape.dims(), 2);
  EXPECT_TRUE(shape.cell_center(3) == shape.centroids.col(3));
}

TEST(CvtShape, TiesGoToTheLowerCentroidAndBinsAreRefused) {
  Matrix c(1, 2);
  c << 0.25, 0.75;
  const qd::CellLayout shape = qd::CellLayout::cvt(c, Vector::Zero(1), Vector::Ones(1));
  EXPECT_EQ(shape.cell_of(Vector::Constant(1, 0.5)), 0u);
  EXPECT_EQ(shape.cell_of(Vector::Constant(1, 0.51)), 1u);
  EXPECT_NE(error_of([&] { shape.bin_indices(0); }).find("a CVT map has no bins"), std::string::npos);
  EXPECT_NE(error_of([&] { shape.cell_of(Vector::Constant(1, std::nan(""))); }).find("not finite"), std::string::npos);
  EXPECT_NE(error_of([&] { shape.cell_of(Vector::Zero(2)); }).find("2 dimensions, the grid 1"), std::string::npos);
}

TEST(CvtShape, BadCentroidsAreRefused) {
  Matrix outside(1, 2);
  outside << 0.5, 1.5;
  EXPECT_NE(error_of([&] {
              qd::CellLayout::cvt(outside, Vector::Zero(1), Vector::Ones(1));
            }).find("centroid 1 is not finite or outside the descriptor range in dimension 0"),
            std::string::npos);
  Matrix nan = Matrix::Constant(1, 1, std::nan(""));
  EXPECT_NE(error_of([&] { qd::CellLayout::cvt(nan, Vector::Zero(1), Vector::Ones(1)); }).find("centroid 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              qd::CellLayout::cvt(Matrix::Constant(2, 1, 0.5), Vector::Zero(1), Vector::Ones(1));
            }).find("descriptor range has 1 dimensions, the grid 2"),
            std::string::npos);
}

// A CVT whose centroids are a grid's cell centres is that grid: the same cells, and a map prior
// whose empty cells take the same imputed values (cell_coordinates are bin indices plus 1/2).
TEST(CvtShape, CentroidsOnAGridsCentresBehaveAsTheGrid) {
  const qd::CellLayout grid = qd::CellLayout::uniform(2, 4, Binning::kFloor);
  const qd::CellLayout cvt = qd::CellLayout::cvt(grid.cell_centers(), grid.lower, grid.upper);
  Vector values = Vector::Constant(16, std::nan(""));
  values[0] = 1.0;
  values[5] = -2.0;
  values[15] = 4.0;
  const prior::MapPrior on_grid("grid", grid, values), on_cvt("cvt", cvt, values);
  for (std::size_t c = 0; c < 16; ++c) {
    EXPECT_EQ(cvt.cell_of(grid.cell_center(c)), c);
    const Vector delta = cvt.cell_coordinates(c) - grid.cell_coordinates(c);
    EXPECT_NEAR(delta[0], 0.5, 1e-12);
    EXPECT_NEAR(delta[1], 0.5, 1e-12);
    EXPECT_NEAR(on_cvt.cell_value(c).value, on_grid.cell_value(c).value, 1e-12) << c;
    EXPECT_NEAR(on_cvt.cell_value(c).variance, on_grid.cell_value(c).variance, 1e-12) << c;
  }
}

TEST(CvtMaps, BinaryAndTextRoundTripBitIdentical) {
  const qd::GridArchive a = cvt_archive(30, 60, 3);
  ASSERT_TRUE(a.shape().is_cvt());
  std::ostringstream bin, text;
  io::write_map_binary(bin, a);
  io::write_map_text(text, a);
  EXPECT_EQ(bin.str().substr(8, 1), std::string(1, '\x02'));  // version 2
  EXPECT_EQ(text.str().rfind("mlei-map-text 2\ndims: 2\ncentroids: 30\n", 0), 0u) << text.str().substr(0, 80);
  for (const std::string& s : {bin.str(), text.str()}) {
    const qd::GridArchive b = io::read_map(s, "m", std::nullopt);
    EXPECT_TRUE(bit_identical(a, b));
    EXPECT_TRUE(b.shape().centroids == a.shape().centroids);
  }
}

TEST(CvtMaps, MalformedCvtFilesAreErrorsAndAHugeCountAllocatesNothing) {
  const std::string head = "mlei-map-text 2\ndims: 1\ncentroids: ";
  const std::string tail = "lower: 0\nupper: 1\ngenome_size: 1\nelites: 0\n";
  auto text = [](const std::string& s) { return error_of([&] { io::read_map(s, "c.txt", std::nullopt); }); };
  EXPECT_NE(text(head + "33554432\n" + tail).find("c.txt:7: the file ends after 0 centroids"), std::string::npos);
  EXPECT_NE(text(head + "0\n" + tail).find("needs at least 1 centroid"), std::string::npos);
  EXPECT_NE(text(head + "1\n" + tail + "0.5 0.5\n").find("c.txt:8: 2 values, a centroid line has 1"),
            std::string::npos);
  EXPECT_NE(text(head + "1\n" + tail + "1.5\n").find("centroid 0 is outside the descriptor range"), std::string::npos);
  EXPECT_NE(text(head + "2\n" + "lower: 0\nupper: 1\ngenome_size: 1\nelites: 1\n0.2\n0.8\n0 0.9 1 0.5\n")
                .find("falls in cell 1, not in the stated cell 0"),
            std::string::npos);

  std::ostringstream out;
  io::write_map_binary(out, cvt_archive(5, 10, 4));
  const std::string good = out.str();
  auto binary = [](const std::string& s, std::size_t max_cells = qd::kDefaultMaxCells) {
    return error_of([&] { qd::decode_archive(s, "c.bin", max_cells); });
  };
  EXPECT_NE(binary(good.substr(0, 60)).find("truncated header"), std::string::npos);
  EXPECT_NE(binary(good, 4).find("5 centroids: a CVT map needs 1 to 4"), std::string::npos);
  std::string huge = good;
  huge[32 + 7] = '\x01';  // K = 2^56 + 5
  EXPECT_NE(binary(huge).find("centroids: a CVT map needs"), std::string::npos);
}

// pymap_elites: archive lines "fitness centroid desc genome" with its centroids_K_D.dat, numbers as
// Python's str() writes them.
TEST(CvtImport, PymapElitesLinesAreRecognisedAndTheirCentroidsChecked) {
  const std::string centroids = "0.2 0.3\n0.8 0.25\n0.5 0.9\n";
  const std::string archive =
      "-1.25 0.2 0.3 0.21 0.33 0.1 0.2 0.3 0.4 \n"
      "3.5 0.5 0.9 0.45 0.8 0.9 0.8 0.7 0.6 \n";
  std::istringstream cin(centroids);
  io::MapReadOptions o;
  o.archive.centroids = io::read_centroids(cin, "centroids_3_2.dat");
  ASSERT_EQ(o.archive.centroids.rows(), 2);
  ASSERT_EQ(o.archive.centroids.cols(), 3);
  io::MapReadReport report;
  const qd::GridArchive a = io::read_map(archive, "archive_10.dat", std::nullopt, o, &report);
  EXPECT_TRUE(a.shape().is_cvt());
  EXPECT_EQ(a.cells(), 3u);
  EXPECT_EQ(a.size(), 2u);
  EXPECT_EQ(a.genome_size(), 4);
  EXPECT_EQ(report.descriptor_dims, 2);
  EXPECT_EQ(report.reward_column, 1);
  EXPECT_NE(report.layout_rule.find("pymap_elites"), std::string::npos) << report.layout_rule;
  ASSERT_NE(a.at(0), nullptr);
  EXPECT_EQ(a.at(0)->reward, -1.25);
  EXPECT_EQ(a.at(0)->descriptor[1], 0.33);
  EXPECT_EQ(a.at(2)->genome[3], 0.6);
  EXPECT_EQ(a.at(1), nullptr);

  // The line names centroid 0, its descriptor is nearest centroid 1: another run's centroids.
  const std::string wrong = "1 0.2 0.3 0.75 0.25 0.1 0.2 0.3 0.4\n";
  EXPECT_NE(error_of([&] {
              io::read_map(wrong, "archive_10.dat", std::nullopt, o);
            }).find("archive_10.dat:1: the line's centroid is centroid 0, but its descriptor's nearest is centroid 1"),
            std::string::npos);
}

TEST(CvtImport, SferesFitnessFirstAndPyribsCsvTakeTheirCellsFromTheCentroids) {
  io::MapReadOptions o;
  o.archive.centroids = Matrix(2, 3);
  o.archive.centroids << 0.2, 0.8, 0.5, 0.3, 0.25, 0.9;
  io::MapReadReport report;
  // Sferes2 cvt_map_elites: "fitness d0 d1 genes", the fitness the only column outside [0, 1].
  const qd::GridArchive s =
      io::read_map("-3 0.21 0.33 0.1 0.2\n2 0.7 0.2 0.5 0.5\n", "a.dat", std::nullopt, o, &report);
  EXPECT_EQ(report.reward_column, 1);
  EXPECT_EQ(s.genome_size(), 2);
  EXPECT_EQ(s.at(1)->reward, 2.0);
  // pyribs CVTArchive: the index is the nearest centroid, checked.
  const std::string csv = "index,objective,measures_0,measures_1,solution_0\n2,1.5,0.45,0.8,0.1\n";
  const qd::GridArchive p = io::read_map(csv, "a.csv", std::nullopt, o);
  EXPECT_EQ(p.at(2)->reward, 1.5);
  const std::string bad = "index,objective,measures_0,measures_1,solution_0\n0,1.5,0.45,0.8,0.1\n";
  EXPECT_NE(error_of([&] {
              io::read_map(bad, "a.csv", std::nullopt, o);
            }).find("index 0 but the measures fall in cell 2 of a CVT of 3 centroids"),
            std::string::npos);
  // Centroids of another dimension, or outside the range.
  o.archive.descriptor_dims = 3;
  EXPECT_NE(error_of([&] {
              io::read_map("-3 0.2 0.3 0.4 0.1\n", "a.dat", std::nullopt, o);
            }).find("the centroids have 2 dimensions, the archive's descriptor 3"),
            std::string::npos);
  o.archive.descriptor_dims = 0;
  o.archive.upper = 0.85;
  EXPECT_NE(error_of([&] { io::read_map(csv, "a.csv", std::nullopt, o); }).find("centroid 2 is outside"),
            std::string::npos);
}

TEST(CvtImport, CentroidFilesRoundTripAndBadOnesNameTheLine) {
  const Matrix c = random_cvt(7, 9).centroids;
  std::ostringstream out;
  io::write_centroids(out, c);
  std::istringstream in(out.str());
  EXPECT_TRUE(io::read_centroids(in, "c") == c);
  auto error = [](const std::string& s) {
    std::istringstream bad(s);
    return error_of([&] { io::read_centroids(bad, "c.dat"); });
  };
  EXPECT_NE(error("").find("c.dat: empty file"), std::string::npos);
  EXPECT_NE(error("0.1 0.2\n0.3\n").find("c.dat:2: 1 values, the first centroid has 2"), std::string::npos);
  EXPECT_NE(error("0.1 nan\n").find("c.dat:1:"), std::string::npos);
}

TEST(CvtPriors, AnArchivePriorAndItsFilledCellsWorkOnACvt) {
  const qd::GridArchive a = cvt_archive(25, 15, 5);
  const prior::PriorPtr p = qd::archive_prior(a, "cvt");
  const std::vector<std::size_t> cells = qd::filled_cells({&a}, qd::CellsFilled::kInAll);
  ASSERT_EQ(cells.size(), a.size());
  const Matrix centers = qd::cell_centers(a.shape(), cells);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Vector x = centers.col(static_cast<Eigen::Index>(i));
    EXPECT_TRUE(p->knows(x));
    EXPECT_EQ((*p)(x), a.at(cells[i])->reward);
  }
}

namespace {

// A pymap_elites run: K centroids in [0, 1]^2 (its centroids_K_2.dat) and the archive of the elites
// of n of them ("fitness centroid desc genome", each desc in its centroid's Voronoi cell), both
// written as pymap_elites writes them (the same doubles, shortest round-trip digits).
struct PymapRun {
  std::string centroids, archive;
  Matrix centroid_matrix;
};

PymapRun pymap_run(int k, int filled, unsigned seed, int genes = 5) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PymapRun run;
  run.centroid_matrix = Matrix(2, k);
  for (int j = 0; j < k; ++j) {
    run.centroid_matrix(0, j) = u(gen);
    run.centroid_matrix(1, j) = u(gen);
    run.centroids += io::detail::shortest(run.centroid_matrix(0, j)) + " " +
                     io::detail::shortest(run.centroid_matrix(1, j)) + "\n";
  }
  const qd::GridArchive cells(qd::CellLayout::cvt(run.centroid_matrix, Vector::Zero(2), Vector::Ones(2)), genes);
  std::vector<bool> taken(static_cast<std::size_t>(k), false);
  for (int lines = 0; lines < filled;) {
    Vector d(2);
    d << u(gen), u(gen);
    const std::size_t c = cells.cell_of(d);
    if (taken[c]) continue;
    taken[c] = true;
    ++lines;
    const auto j = static_cast<Eigen::Index>(c);
    std::string line = io::detail::shortest(-3 * u(gen)) + " " + io::detail::shortest(run.centroid_matrix(0, j)) + " " +
                       io::detail::shortest(run.centroid_matrix(1, j)) + " " + io::detail::shortest(d[0]) + " " +
                       io::detail::shortest(d[1]);
    for (int g = 0; g < genes; ++g) line += " " + io::detail::shortest(u(gen));
    run.archive += line + " \n";
  }
  return run;
}

io::MapReadOptions with_centroids(const std::string& text) {
  io::MapReadOptions o;
  std::istringstream in(text);
  o.archive.centroids = io::read_centroids(in, "centroids_40_2.dat");
  return o;
}

}  // namespace

// The two silent misreads of a pymap_elites archive: an explicit fitness-first layout with
// no centroids, and another run's centroids (even with merges allowed). Both refused, saying what
// the file looks like; files that only resemble it still read.
TEST(CvtImport, APymapElitesArchiveReadWrongIsRefusedNotMisread) {
  const PymapRun run = pymap_run(40, 30, 11);
  // Read right, with its own centroids.
  io::MapReadReport report;
  const qd::GridArchive right = io::read_map(run.archive, "archive_5000.dat", std::nullopt,
                                             with_centroids(run.centroids), &report);
  EXPECT_EQ(right.size(), 30u);
  EXPECT_EQ(right.genome_size(), 5);
  EXPECT_NE(report.layout_rule.find("pymap_elites"), std::string::npos);

  // 1. No centroids, the layout given as fitness first with 2 descriptor columns on a floor grid.
  io::MapReadOptions grid;
  grid.archive.descriptor_dims = 2;
  grid.archive.bins = 100;
  grid.archive.binning = qd::Binning::kFloor;
  const std::string no_centroids = error_of([&] { io::read_map(run.archive, "archive_5000.dat", std::nullopt, grid); });
  EXPECT_NE(no_centroids.find("archive_5000.dat: the lines look like pymap_elites' (fitness, centroid, descriptor, "
                              "genome): on every line columns 4..5 lie in the Voronoi cell of columns 2..3"),
            std::string::npos)
      << no_centroids;
  EXPECT_NE(no_centroids.find("Give the run's centroids file (ArchiveImportOptions::centroids)"), std::string::npos);
  grid.archive.reward_column = 1;  // said outright: the same
  EXPECT_NE(error_of([&] { io::read_map(run.archive, "a.dat", std::nullopt, grid); }).find("look like pymap_elites'"),
            std::string::npos);

  // 2. Another run's centroids (the same K and D): none of the lines' centroid columns is among them.
  io::MapReadOptions other = with_centroids(pymap_run(40, 30, 12).centroids);
  for (const double merges : {0.01, 1.0}) {
    other.archive.max_merged_fraction = merges;
    const std::string wrong = error_of([&] { io::read_map(run.archive, "archive_5000.dat", std::nullopt, other); });
    EXPECT_NE(wrong.find("archive_5000.dat:1: the lines are pymap_elites' (fitness, centroid, descriptor, genome), but "
                         "this line's centroid (columns 2..3: "),
              std::string::npos)
        << wrong;
    EXPECT_NE(wrong.find("is none of the 40 centroids given: the centroids file belongs to another run"),
              std::string::npos)
        << wrong;
  }
  // Half the run's centroids moved: the first line whose centroid is not among them is named.
  Matrix half = run.centroid_matrix;
  half.rightCols(20).array() += 1e-3;
  std::string moved;
  for (Eigen::Index j = 0; j < half.cols(); ++j)
    moved += io::detail::shortest(half(0, j)) + " " + io::detail::shortest(half(1, j)) + "\n";
  const std::string partly = error_of([&] { io::read_map(run.archive, "a.dat", std::nullopt, with_centroids(moved)); });
  EXPECT_NE(partly.find("belongs to another run"), std::string::npos) << partly;

  // Files that are not pymap_elites' read as before: a Sferes2 fitness-first CVT archive whose genes
  // are unrelated to the descriptor, or start with it (a toy task's descriptor = its first genes).
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::string unrelated, toy;
  for (int i = 0; i < 30; ++i) {
    const double d0 = u(gen), d1 = u(gen), f = -3 * u(gen);
    std::string genes;
    for (int g = 0; g < 4; ++g) genes += " " + io::detail::shortest(u(gen));
    const std::string fd = io::detail::shortest(f) + " " + io::detail::shortest(d0) + " " + io::detail::shortest(d1);
    unrelated += fd + genes + "\n";
    toy += fd + " " + io::detail::shortest(d0) + " " + io::detail::shortest(d1) + genes + "\n";
  }
  io::MapReadOptions loose = grid;
  loose.archive.max_merged_fraction = 1;
  EXPECT_EQ(io::read_map(unrelated, "u.dat", std::nullopt, loose).genome_size(), 4);
  EXPECT_EQ(io::read_map(toy, "t.dat", std::nullopt, loose).genome_size(), 6);
  io::MapReadOptions cvt = with_centroids(run.centroids);
  cvt.archive.max_merged_fraction = 1;
  EXPECT_EQ(io::read_map(unrelated, "u.dat", std::nullopt, cvt).genome_size(), 4);
  EXPECT_EQ(io::read_map(toy, "t.dat", std::nullopt, cvt).genome_size(), 6);
  // Three lines are too few to tell: read as given (the signature needs 4).
  std::size_t end = 0;
  for (int line = 0; line < 3; ++line) end = run.archive.find('\n', end) + 1;
  EXPECT_EQ(io::read_map(run.archive.substr(0, end), "a.dat", std::nullopt, grid).genome_size(), 7);
}

// io::save_map writes a CVT map's centroids next to a file that keeps no cells, and both read back.
TEST(CvtMaps, SavingToAFormatWithoutCellsWritesTheCentroidsToo) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Matrix c(2, 12);
  for (Eigen::Index j = 0; j < c.cols(); ++j) c.col(j) << u(gen), u(gen);
  qd::GridArchive a(qd::CellLayout::cvt(c, Vector::Zero(2), Vector::Ones(2)), 3);
  for (int i = 0; i < 40; ++i) {
    Vector d(2), g(3);
    d << u(gen), u(gen);
    g << u(gen), u(gen), u(gen);
    a.insert(d, -1 - u(gen), g);
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mlei_cvt_save_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"m.dat", "m.csv"}) {
    const std::vector<std::filesystem::path> written = io::save_map(dir / name, a);
    ASSERT_EQ(written.size(), 2u) << name;
    EXPECT_EQ(written[0], dir / name);
    EXPECT_EQ(written[1], dir / "m.centroids.dat");
    EXPECT_EQ(written[1], io::centroids_path(dir / name));
    io::MapReadOptions o;
    o.archive.centroids = io::load_centroids(written[1]);
    const qd::GridArchive back = io::load_map(dir / name, o);
    EXPECT_EQ(back.size(), a.size()) << name;
    EXPECT_TRUE(back.shape().centroids == a.shape().centroids) << name;
  }
  EXPECT_EQ(io::save_map(dir / "m.bin", a).size(), 1u);  // the binary and text formats keep their cells
  EXPECT_EQ(io::save_map(dir / "m.txt", a).size(), 1u);
  std::filesystem::remove_all(dir);
}
