// `mlei map info | convert | plot`: look at, convert and draw behavior-performance maps in any of
// the formats of docs/map-format.md (mlei binary, mlei text, Sferes2 archive_*.dat).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figures.hpp"
#include "import_flags.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/map_summary.hpp"
#include "mlei/io/text_numbers.hpp"

namespace mlei::cli {
namespace {

struct MapArgs {
  std::string input, output, figure;
  ImportFlags import;
  std::vector<double> scale;
};

std::string num(double v) { return io::detail::shortest(v); }

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

io::MapReadOptions read_options(const MapArgs& a) {
  io::MapReadOptions o;
  o.archive = import_options(a.import);
  if (!a.import.centroids.empty()) o.archive.centroids = io::load_centroids(a.import.centroids);
  return o;
}

qd::GridArchive load(const MapArgs& a, io::MapReadReport& report) {
  qd::GridArchive archive = io::load_map(a.input, read_options(a), &report);
  if (report.format == io::MapFormat::kSferes || report.format == io::MapFormat::kPyribsCsv)
    std::printf(
        "%s import: %zu lines, reward column %d, descriptor dims %d (%s), genome size %d, %zu lines "
        "merged into already filled cells (the better kept)\n",
        io::to_string(report.format).c_str(), report.lines, report.reward_column, report.descriptor_dims,
        report.layout_rule.c_str(), report.genome_size, report.merged);
  return archive;
}

void info(const MapArgs& a) {
  io::MapReadReport report;
  qd::GridArchive archive = load(a, report);
  io::MapSummary s = io::summarize(archive);
  std::printf("file: %s\n", a.input.c_str());
  std::printf("format: %s\n", io::to_string(report.format).c_str());
  std::printf("dims: %d\n", s.dims);
  if (s.cvt)
    std::printf("centroids: %zu (a CVT: the cell of a descriptor is its nearest centroid)\n", s.cells);
  else
    std::printf("bins: %s (%s binning)\n", join(s.bins).c_str(), to_string(s.binning).c_str());
  std::string lower, upper;
  for (int d = 0; d < s.dims; ++d) {
    lower += (d ? " " : "") + num(archive.shape().lower[d]);
    upper += (d ? " " : "") + num(archive.shape().upper[d]);
  }
  std::printf("descriptor range: lower %s, upper %s\n", lower.c_str(), upper.c_str());
  std::printf("genome size: %d\n", s.genome_size);
  std::printf("cells: %zu\n", s.cells);
  std::printf("filled cells: %zu\n", s.filled);
  std::printf("coverage: %.2f %%\n", 100.0 * s.coverage);
  if (!s.best_reward) {
    std::printf("best reward: none (empty map)\n");
    return;
  }
  std::string center;
  for (double v : s.best_center) center += (center.empty() ? "" : " ") + num(v);
  if (s.cvt)
    std::printf("best reward: %s in cell %zu (centroid %s)\n", num(*s.best_reward).c_str(), s.best_cell,
                center.c_str());
  else
    std::printf("best reward: %s in cell %zu (bins %s)\n", num(*s.best_reward).c_str(), s.best_cell,
                join(s.best_bins).c_str());
  const auto& q = *s.reward_quantiles;
  std::printf("reward quantiles: min %s, 25%% %s, median %s, 75%% %s, max %s\n", num(q[0]).c_str(), num(q[1]).c_str(),
              num(q[2]).c_str(), num(q[3]).c_str(), num(q[4]).c_str());
}

void convert(const MapArgs& a) {
  std::optional<io::MapFormat> out_format = io::format_from_extension(a.output);
  if (!out_format)
    throw InputError("OUT '" + a.output +
                     "': unknown map extension (use .bin, .txt or .map, .dat for Sferes2, .csv for pyribs)");
  io::MapReadReport report;
  qd::GridArchive archive = load(a, report);
  // A CVT map's centroids go next to a file that keeps no cells (io::save_map), so that it reads
  // back (and pymap_elites or pyribs can use them).
  const std::vector<std::filesystem::path> written = io::save_map(a.output, archive, *out_format);
  std::printf("wrote %s: %s format, %zu elites in %zu cells\n", a.output.c_str(), io::to_string(*out_format).c_str(),
              archive.size(), archive.cells());
  const bool keeps_no_cells = *out_format == io::MapFormat::kSferes || *out_format == io::MapFormat::kPyribsCsv;
  if (written.size() > 1) {
    std::printf("wrote %s: the %zu centroids; a %s file keeps no cells: read it back with --centroids %s\n",
                written[1].string().c_str(), archive.cells(), io::to_string(*out_format).c_str(),
                written[1].string().c_str());
  } else if (keeps_no_cells) {
    std::printf("note: a %s file keeps no grid shape; read it back with the same --bins, --binning, --range\n",
                io::to_string(*out_format).c_str());
  }
}

// The map goes to python/plot_map.py as a temporary text map, so the script reads one format
// whatever the input was (the import options apply here).
void plot(const MapArgs& a) {
  if (!a.scale.empty() && (a.scale.size() != 2 || !(a.scale[0] < a.scale[1])))
    throw InputError("--scale needs two numbers MIN MAX, MIN < MAX");
  io::MapReadReport report;
  const qd::GridArchive archive = load(a, report);
  const std::filesystem::path text =
      std::filesystem::temp_directory_path() / ("mlei-plot-" + std::to_string(::getpid()) + ".txt");
  io::save_map(text, archive, io::MapFormat::kText);
  std::vector<std::string> args{text.string(), a.figure, "--title",
                                std::filesystem::path(a.input).filename().string() + " (" +
                                    std::to_string(archive.dims()) + "-D, " + std::to_string(archive.size()) +
                                    " elites)"};
  if (!a.scale.empty()) args.insert(args.end(), {"--scale", num(a.scale[0]), num(a.scale[1])});
  const PythonRun run = run_python("plot_map.py", args);
  std::error_code ignored;
  std::filesystem::remove(text, ignored);
  if (run.exit_code != 0)
    throw Error(
        "the map could not be drawn (plot_map.py exited with " + std::to_string(run.exit_code) +
        "): it needs python3 with matplotlib and numpy (Debian: python3-matplotlib). The command was: " + run.command);
  std::printf("wrote %s\n", a.figure.c_str());
}

}  // namespace

void add_map_command(CLI::App& app) {
  auto* map = app.add_subcommand(
      "map",
      "Behavior-performance maps (MAP-Elites archives): print a summary, convert between formats, draw them.\n"
      "Formats (docs/map-format.md): .bin mlei binary, .txt/.map mlei text, .dat Sferes2 archive_*.dat, .csv pyribs;\n"
      "an input's format is recognised from its content, else its extension.");
  map->require_subcommand(1);
  auto args = std::make_shared<MapArgs>();

  auto* info_cmd = map->add_subcommand(
      "info",
      "Print a map's format, dimensions, cells (bins or CVT centroids), genome size, coverage, best elite and\n"
      "reward quantiles");
  info_cmd->add_option("FILE", args->input, "The map file")->required();
  add_import_flags(info_cmd, args->import);
  info_cmd->callback([args] { info(*args); });

  auto* convert_cmd = map->add_subcommand(
      "convert",
      "Convert a map to the format given by OUT's extension (.bin, .txt/.map, .dat or .csv); written atomically");
  convert_cmd->add_option("IN", args->input, "The map to read")->required();
  convert_cmd->add_option("OUT", args->output, "The map to write")->required();
  add_import_flags(convert_cmd, args->import);
  convert_cmd->callback([args] { convert(*args); });

  auto* plot_cmd = map->add_subcommand(
      "plot",
      "Draw a heat-map of a map's rewards with matplotlib (python/plot_map.py). Dimensions are nested 2-D grids\n"
      "(Cully et al. 2015): dims 0, 1 place a cell in a small grid, dims 2, 3 the small grid in a block, dims 4, 5\n"
      "the block. A CVT map is drawn as its Voronoi cells (2-D), or its centroids seen along dims 0 and 1.\n"
      "Empty cells are grey.");
  plot_cmd->add_option("FILE", args->input, "The map file")->required();
  plot_cmd->add_option("--out", args->figure, "The figure to write; its extension picks the format: .png, .svg, .pdf")
      ->required();
  plot_cmd->add_option("--scale", args->scale, "Colour scale MIN MAX (default: the map's lowest and highest reward)")
      ->expected(2);
  add_import_flags(plot_cmd, args->import);
  plot_cmd->callback([args] { plot(*args); });
}

}  // namespace mlei::cli
