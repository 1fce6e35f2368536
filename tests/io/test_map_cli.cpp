// The `mlei map` commands end to end: exit codes, what they print, the files they write.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "mlei/io/map_file.hpp"
#include "run_mlei.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kFixture = std::string(MLEI_SHARED_DIR) + "/fixtures/ite_nature2015_archive0.dat";

using mlei::test::CliResult;
using mlei::test::run_mlei;

class MapCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mlei_test_map_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(MapCli, InfoOnTheIteFixture) {
  CliResult r = run_mlei("map info " + kFixture);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* line : {"format: sferes", "dims: 6", "bins: 5 5 5 5 5 5 (round binning)", "genome size: 36",
                           "cells: 15625", "filled cells: 13161", "coverage: 84.23 %", "best reward: 2.13",
                           "reward quantiles: min -0.43,", "max 2.13", "0 lines merged"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
}

TEST_F(MapCli, ConvertsThroughEveryFormatAndBack) {
  ASSERT_EQ(run_mlei("map convert " + kFixture + " " + path("m.bin")).code, 0);
  ASSERT_EQ(run_mlei("map convert " + path("m.bin") + " " + path("m.txt")).code, 0);
  ASSERT_EQ(run_mlei("map convert " + path("m.txt") + " " + path("m.dat")).code, 0);
  ASSERT_EQ(run_mlei("map convert " + path("m.dat") + " " + path("m.csv")).code, 0);
  const CliResult back = run_mlei("map convert " + path("m.csv") + " " + path("back.bin"));
  ASSERT_EQ(back.code, 0) << back.out;
  EXPECT_NE(back.out.find("pyribs-csv import: 13161 lines"), std::string::npos) << back.out;
  mlei::qd::GridArchive original = mlei::io::load_map(kFixture);
  EXPECT_TRUE(mlei::io::load_map(path("back.bin")) == original);
  EXPECT_TRUE(mlei::io::load_map(path("m.bin")) == original);
  EXPECT_TRUE(mlei::io::load_map(path("m.txt")) == original);
  EXPECT_TRUE(mlei::io::load_map(path("m.dat")) == original);
  // Floor binning does not fit this archive: its collisions are refused, then accepted when allowed.
  CliResult floor = run_mlei("map convert " + kFixture + " " + path("f.bin") + " --binning floor --bins 5");
  EXPECT_EQ(floor.code, 2);
  EXPECT_NE(floor.out.find("--allow-merges"), std::string::npos) << floor.out;
  EXPECT_FALSE(fs::exists(path("f.bin")));
  floor = run_mlei("map convert " + kFixture + " " + path("f.bin") + " --binning floor --bins 5 --allow-merges");
  ASSERT_EQ(floor.code, 0) << floor.out;
  EXPECT_EQ(floor.out.find("0 lines merged"), std::string::npos) << floor.out;
}

// The heat-map is drawn by python/plot_map.py (tests/python has its layout and colour tests).
TEST_F(MapCli, PlotWritesPngAndSvg) {
  for (const auto& [name, magic] : {std::pair<std::string, std::string>{"map.png", "\x89PNG\r\n\x1a\n"},
                                    {"map.svg", "<?xml"}}) {
    CliResult r = run_mlei("map plot " + kFixture + " --out " + path(name) + " --scale 0 2.5");
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream in(path(name), std::ios::binary);
    std::string head(magic.size(), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    EXPECT_EQ(head, magic) << name;
  }
  EXPECT_EQ(run_mlei("map plot " + kFixture + " --out " + path("x.png") + " --scale 2 1").code, 2);
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(MapCli, BadInputExitsWithCode2AndNamesTheFile) {
  std::ofstream(path("bad.dat")) << "0.1 2 0.5\n0.2 oops 0.5\n";
  CliResult r = run_mlei("map info " + path("bad.dat"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.dat:2: value 'oops' is not a number"), std::string::npos) << r.out;
  std::ofstream(path("empty.bin")).close();
  r = run_mlei("map info " + path("empty.bin"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("empty.bin: empty file"), std::string::npos) << r.out;
  EXPECT_EQ(run_mlei("map info " + kFixture + " --binning ceil").code, 2);
  EXPECT_EQ(run_mlei("map convert " + kFixture + " " + path("out.xyz")).code, 2);
  EXPECT_FALSE(fs::exists(path("out.xyz")));
  EXPECT_EQ(run_mlei("map info " + path("missing.bin")).code, 2);
}

// The library's error names the options field; the command line names the flag that sets it instead.
TEST_F(MapCli, AnUndecidableLayoutNamesTheFlagThatDecidesIt) {
  std::ofstream(path("unit.dat")) << "0.1 0.2 0.3 0.4\n0.2 0.3 0.4 0.5\n";
  CliResult r = run_mlei("map info " + path("unit.dat"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("every value is in [0, 1]"), std::string::npos) << r.out;
  // The command line names its flags, not the library's C++ fields.
  EXPECT_NE(r.out.find("give --reward-column (and --descriptor-dims)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("ArchiveImportOptions"), std::string::npos) << r.out;
  // Fitness first: the reward is detected in column 1, the descriptor's size is given.
  std::ofstream(path("ff.dat")) << "-3 0.1 0.2 0.5\n-1 0.9 0.8 0.5\n";
  r = run_mlei("map info " + path("ff.dat") + " --descriptor-dims 2");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("reward column 1, descriptor dims 2 (detected"), std::string::npos) << r.out;
  EXPECT_EQ(run_mlei("map info " + path("ff.dat") + " --reward-column -1").code, 2);
}

// A pymap_elites run's two files: centroids_K_D.dat and archive_N.dat ("fitness centroid desc genome").
TEST_F(MapCli, APymapElitesArchiveWithItsCentroidsGoesThroughEveryFormat) {
  {
    std::ofstream c(path("centroids_3_2.dat")), a(path("archive_100.dat"));
    c << "0.2 0.3 \n0.8 0.25 \n0.5 0.9 \n";
    a << "-1.25 0.2 0.3 0.21 0.33 0.1 0.2 0.3 \n3.5 0.5 0.9 0.45 0.8 0.9 0.8 0.7 \n";
  }
  const std::string centroids = " --centroids " + path("centroids_3_2.dat");
  CliResult info = run_mlei("map info " + path("archive_100.dat") + centroids);
  ASSERT_EQ(info.code, 0) << info.out;
  for (const char* line : {"(pymap_elites: fitness, centroid, descriptor, genome)", "centroids: 3 (a CVT",
                           "filled cells: 2", "best reward: 3.5 in cell 2 (centroid 0.5 0.9)"})
    EXPECT_NE(info.out.find(line), std::string::npos) << line << "\n" << info.out;

  CliResult without = run_mlei("map info " + path("archive_100.dat"));
  EXPECT_EQ(without.code, 2);
  EXPECT_NE(without.out.find("its centroids file: --centroids"), std::string::npos)
      << without.out;

  ASSERT_EQ(run_mlei("map convert " + path("archive_100.dat") + " " + path("m.bin") + centroids).code, 0);
  ASSERT_EQ(run_mlei("map convert " + path("m.bin") + " " + path("m.txt")).code, 0);
  CliResult to_dat = run_mlei("map convert " + path("m.txt") + " " + path("m.dat"));
  ASSERT_EQ(to_dat.code, 0) << to_dat.out;
  EXPECT_NE(to_dat.out.find("read it back with --centroids " + path("m.centroids.dat")), std::string::npos)
      << to_dat.out;
  ASSERT_EQ(run_mlei("map convert " + path("m.dat") + " " + path("back.bin") + " --centroids " +
                     path("m.centroids.dat"))
                .code,
            0);
  EXPECT_TRUE(mlei::io::load_map(path("back.bin")) == mlei::io::load_map(path("m.bin")));
  EXPECT_EQ(run_mlei("map plot " + path("m.bin") + " --out " + path("m.svg")).code, 0);
  EXPECT_TRUE(fs::file_size(path("m.svg")) > 0);
}

// The command on a pymap_elites archive, and another run's centroids: refused with what the
// file looks like, in the command line's own words (its flags, not the library's C++ fields).
TEST_F(MapCli, APymapElitesArchiveWithWrongOptionsIsRefusedSayingWhy) {
  {
    std::ofstream c(path("centroids_4_2.dat")), other(path("other_4_2.dat")), a(path("archive_100.dat"));
    c << "0.2 0.2\n0.8 0.2\n0.2 0.8\n0.8 0.8\n";
    other << "0.25 0.2\n0.75 0.2\n0.25 0.8\n0.75 0.8\n";
    a << "-0.5 0.2 0.2 0.25 0.15 0.1 0.2 0.3 0.4 0.5\n"
         "2.5 0.8 0.8 0.75 0.9 0.3 0.4 0.5 0.6 0.7\n"
         "1.5 0.2 0.8 0.1 0.7 0.5 0.6 0.7 0.8 0.9\n"
         "-1.5 0.8 0.2 0.9 0.3 0.7 0.8 0.9 0.1 0.2\n";
  }
  const CliResult wrong =
      run_mlei("map info " + path("archive_100.dat") + " --descriptor-dims 2 --bins 100 --binning floor");
  EXPECT_EQ(wrong.code, 2) << wrong.out;
  EXPECT_NE(wrong.out.find("look like pymap_elites' (fitness, centroid, descriptor, genome)"), std::string::npos)
      << wrong.out;
  EXPECT_NE(wrong.out.find("Give the run's centroids file (--centroids)"), std::string::npos) << wrong.out;
  EXPECT_EQ(wrong.out.find("ArchiveImportOptions"), std::string::npos) << wrong.out;
  for (const char* merges : {"", " --allow-merges"}) {
    const CliResult other =
        run_mlei("map info " + path("archive_100.dat") + " --centroids " + path("other_4_2.dat") + merges);
    EXPECT_EQ(other.code, 2) << other.out;
    EXPECT_NE(other.out.find("archive_100.dat:1: the lines are pymap_elites'"), std::string::npos) << other.out;
    EXPECT_NE(other.out.find("the centroids file belongs to another run"), std::string::npos) << other.out;
  }
  const CliResult right = run_mlei("map info " + path("archive_100.dat") + " --centroids " + path("centroids_4_2.dat"));
  EXPECT_EQ(right.code, 0) << right.out;
  EXPECT_NE(right.out.find("genome size: 5"), std::string::npos) << right.out;
}
