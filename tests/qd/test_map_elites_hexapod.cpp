// `mlei map-elites --task hexapod`: the paper's map shape, and the same map on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/io/map_file.hpp"
#include "run_mlei.hpp"

namespace fs = std::filesystem;
using namespace mlei;

TEST(MapElitesHexapod, BodyOrientationMapOnOneAndTwoThreads) {
  fs::path dir = test::fresh_dir("mlei_me_hexapod");
  std::vector<qd::GridArchive> maps;
  for (const char* threads : {"1", "2"}) {
    fs::path out = dir / (std::string("h") + threads + ".bin");
    std::vector<std::string> args = {"map-elites", "--task", "hexapod", "--env", "flat", "--damage", "none",
                                     "--ctrl", "54", "--evaluations", "12", "--initial", "8", "--batch", "4",
                                     "--seed", "3", "--threads", threads, "--quiet", "--out", out.string()};
    ASSERT_EQ(test::run_mlei(args, dir / "log.txt"), 0) << test::read_text(dir / "log.txt");
    maps.push_back(io::load_map(out));
  }
  const qd::GridArchive& map = maps[0];
  EXPECT_TRUE(maps[0] == maps[1]);
  EXPECT_EQ(map.cells(), 15625u);
  EXPECT_EQ(map.genome_size(), 54);
  EXPECT_EQ(map.shape().binning, Binning::kFloor);
  ASSERT_GT(map.size(), 0u);
  for (const qd::Elite* e : map.elites())
    for (double v : e->descriptor) {
      // Body orientation takes the values {0, 0.2, ..., 0.8}, each in its own bin.
      EXPECT_NEAR(v * 5, std::round(v * 5), 1e-9) << v;
      EXPECT_LE(v, 0.8 + 1e-12);
    }
  fs::remove_all(dir);
}
