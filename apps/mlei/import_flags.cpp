#include "import_flags.hpp"

#include "commands.hpp"

namespace mlei::cli {

std::vector<const CLI::Option*> add_import_flags(CLI::App* cmd, ImportFlags& a) {
  std::vector<const CLI::Option*> added;
  added.push_back(
      cmd->add_option("--descriptor-dims", a.descriptor_dims,
                      "Sferes .dat input only: how many columns are the descriptor (0 = infer: see --reward-column)")
          ->check(at_least(0))
          ->capture_default_str());
  added.push_back(
      cmd->add_option(
             "--reward-column", a.reward_column,
             "Sferes .dat input only: 1-based column of the reward: 1 for fitness-first lines (then give\n"
             "--descriptor-dims), D+1 after a D-D descriptor; 0 = detect: the one column with values outside [0, 1]")
          ->check(at_least(0))
          ->capture_default_str());
  added.push_back(cmd->add_flag(
      "--allow-merges", a.allow_merges,
      "Sferes .dat and pyribs .csv input only: accept a file where over 1 % of the lines fall into already filled "
      "cells\n"
      "(the sign of a wrong layout or grid; e.g. a CVT archive forced onto a grid); the better elite is kept"));
  added.push_back(
      cmd->add_option("--bins", a.bins, "Sferes .dat and pyribs .csv input only: bins per descriptor dimension")
          ->check(at_least(1))
          ->capture_default_str());
  added.push_back(
      cmd->add_option("--binning", a.binning,
                      "Sferes .dat and pyribs .csv input only: round (bin = round(v (bins-1)), Sferes2/ITE) or floor\n"
                      "(bin = floor(v bins), pyribs)")
          ->capture_default_str());
  added.push_back(
      cmd->add_option("--range", a.range,
                      "Sferes .dat and pyribs .csv input only: descriptor range LOW HIGH of every dimension")
          ->expected(2)
          ->capture_default_str());
  added.push_back(
      cmd->add_option("--centroids", a.centroids,
                      "Sferes .dat and pyribs .csv input only: a CVT archive's centroids file (K lines of D numbers,\n"
                      "pymap_elites' centroids_K_D.dat): the cells are these centroids, --bins and --binning unused.\n"
                      "pymap_elites' 'fitness centroid descriptor genome' lines are recognised")
          ->check(CLI::ExistingFile));
  return added;
}

io::ArchiveImportOptions import_options(const ImportFlags& a) {
  io::ArchiveImportOptions o;
  o.descriptor_dims = a.descriptor_dims;
  o.reward_column = a.reward_column;
  if (a.allow_merges) o.max_merged_fraction = 1.0;
  o.bins = a.bins;
  o.binning = parse_binning(a.binning, "--binning");
  o.lower = a.range[0];
  o.upper = a.range[1];
  return o;
}

}  // namespace mlei::cli
