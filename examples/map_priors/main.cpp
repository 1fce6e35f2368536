// MLEI over behavior-performance maps read from files (any format mlei reads: .bin, .txt, a
// Sferes2 archive_*.dat, a pyribs .csv), one prior per map, as a robot would adapt with them.
//
//   map_priors [--descriptor-dims D] [--centroids FILE] MAP_FILE...
//
// --descriptor-dims is for fitness-first Sferes archives ("fitness d0 .. d(D-1) genes"), whose
// descriptor size cannot be told from the values (docs/map-format.md); the reward column is found.
// --centroids is for CVT-MAP-Elites archives (e.g. pymap_elites' archive_N.dat with its
// centroids_K_D.dat): the cells are the centroids, the same for every map.
//
// The "robot" here is a stand-in: the first map's rewards, lowered by 30 % in the cells whose
// centre lies in the lower half of the first descriptor dimension (a damage that those gaits suffer
// from). With a real robot, run the elite's genome instead and tell the measured reward.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/qd/map_priors.hpp"

int main(int argc, char** argv) {
  using namespace mlei;
  io::MapReadOptions read;
  std::vector<std::string> files;
  std::string centroids;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--descriptor-dims" && i + 1 < argc)
      read.archive.descriptor_dims = std::stoi(argv[++i]);
    else if (arg == "--centroids" && i + 1 < argc)
      centroids = argv[++i];
    else
      files.push_back(arg);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [--descriptor-dims D] [--centroids FILE] MAP_FILE...\n", argv[0]);
    return 2;
  }
  try {
    if (!centroids.empty()) read.archive.centroids = io::load_centroids(centroids);
    std::vector<qd::GridArchive> maps;
    for (const std::string& f : files) maps.push_back(io::load_map(f, read));
    std::vector<const qd::GridArchive*> archives;
    std::vector<prior::PriorPtr> priors;
    for (std::size_t k = 0; k < maps.size(); ++k) {
      archives.push_back(&maps[k]);
      priors.push_back(qd::archive_prior(maps[k], files[k]));
    }
    const std::vector<std::size_t> cells = qd::filled_cells(archives, qd::CellsFilled::kInAny);
    const CellLayout& grid = maps.front().shape();
    bo::Options options;  // MLEI; the first trial is the cell the maps predict best
    options.initial_samples = 0;
    bo::Optimizer optimizer(Box::unit(grid.dims()), qd::cell_centers(grid, cells), priors, options);

    auto robot = [&](std::size_t cell) {
      const Vector center = grid.cell_center(cell);
      const double base = priors.front()->value_at(center).value;
      return center[0] < 0.5 * (grid.lower[0] + grid.upper[0]) ? 0.7 * base : base;
    };
    for (int trial = 1; trial <= 10; ++trial) {
      const bo::Suggestion s = optimizer.ask();
      const std::size_t cell = cells[static_cast<std::size_t>(s.candidate)];
      const double reward = robot(cell);  // run maps[s.prior].at(cell)->genome on the robot
      optimizer.tell(s.x, reward);
      std::printf("trial %2d: map %s, cell %zu, reward %.3f\n", trial,
                  priors[static_cast<std::size_t>(s.prior)]->name().c_str(), cell, reward);
    }
    std::printf("best reward %.3f over %zu %s of %zu maps\n", optimizer.best_reward(), cells.size(),
                grid.is_cvt() ? "CVT cells" : "cells", maps.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "map_priors: %s\n", e.what());
    return 2;
  }
}
