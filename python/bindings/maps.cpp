// Maps: mlei.Archive (a MAP-Elites archive, grid or CVT), read_map / write_map for every format, and
// the centroids files of CVT maps.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/map_shrinkage.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/qd/map_priors.hpp"

namespace mlei::python {
namespace {

std::string insertion_name(qd::Insertion i) {
  switch (i) {
    case qd::Insertion::kNew:
      return "new";
    case qd::Insertion::kImproved:
      return "improved";
    case qd::Insertion::kRejected:
      return "rejected";
  }
  return "rejected";
}

io::MapFormat parse_format(const std::string& name) {
  for (io::MapFormat f :
       {io::MapFormat::kBinary, io::MapFormat::kText, io::MapFormat::kSferes, io::MapFormat::kPyribsCsv})
    if (name == io::to_string(f)) return f;
  throw InputError("write_map: unknown format '" + name + "' (known: binary, text, sferes, pyribs-csv)");
}

Vector range_bound(const py::handle& value, int dims, const std::string& what) {
  const Vector v = to_vector(value, what);
  if (v.size() == 1) return Vector::Constant(dims, v[0]);
  require(v.size() == dims,
          what + ": expected 1 or " + std::to_string(dims) + " values, got " + std::to_string(v.size()));
  return v;
}

py::object elite_dict(const qd::Elite* e) {
  using namespace py::literals;
  if (!e) return py::none();
  return py::dict("index"_a = e->cell, "objective"_a = e->reward, "measures"_a = to_numpy(e->descriptor),
                  "solution"_a = to_numpy(e->genome));
}

PyArchive grid_archive(const py::handle& bins, int dims, const py::handle& lower, const py::handle& upper,
                       const std::string& binning, int genome_size) {
  std::vector<int> b;
  if (PyLong_Check(bins.ptr())) {
    require(dims >= 1, "Archive.grid: give dims (at least 1) with a single bin count");
    b.assign(static_cast<std::size_t>(dims), bins.cast<int>());
  } else {
    b = bins.cast<std::vector<int>>();
    require(dims == 0 || dims == static_cast<int>(b.size()),
            "Archive.grid: dims is " + std::to_string(dims) + " but bins has " + std::to_string(b.size()) + " entries");
  }
  require(!b.empty(), "Archive.grid: no dimension");
  const int d = static_cast<int>(b.size());
  CellLayout shape;
  shape.bins = b;
  shape.lower = range_bound(lower, d, "lower");
  shape.upper = range_bound(upper, d, "upper");
  shape.binning = parse_binning(binning);
  shape.validate();
  require(genome_size >= 0, "Archive.grid: genome_size must be at least 0");
  return {std::make_shared<qd::GridArchive>(shape, genome_size)};
}

PyArchive cvt_archive(const py::handle& centroids, const py::handle& lower, const py::handle& upper, int genome_size) {
  Matrix c = to_points(centroids, "centroids");
  const int d = static_cast<int>(c.rows());
  CellLayout shape = CellLayout::cvt(std::move(c), range_bound(lower, d, "lower"), range_bound(upper, d, "upper"));
  shape.validate();
  require(genome_size >= 0, "Archive.cvt: genome_size must be at least 0");
  return {std::make_shared<qd::GridArchive>(shape, genome_size)};
}

/// The archive's elites as arrays, in increasing cell order (pyribs' ArchiveDataFrame columns).
py::dict as_arrays(const qd::GridArchive& a) {
  using namespace py::literals;
  const std::vector<const qd::Elite*> e = a.elites();
  const std::size_t n = e.size(), d = static_cast<std::size_t>(a.dims()), g = static_cast<std::size_t>(a.genome_size());
  const auto k = [](std::size_t j) { return static_cast<Eigen::Index>(j); };
  return py::dict(
      "index"_a = column<long>(n, [&](std::size_t i) { return e[i]->cell; }),
      "objective"_a = column<double>(n, [&](std::size_t i) { return e[i]->reward; }),
      "measures"_a = table<double>(n, d, [&](std::size_t i, std::size_t j) { return e[i]->descriptor[k(j)]; }),
      "solution"_a = table<double>(n, g, [&](std::size_t i, std::size_t j) { return e[i]->genome[k(j)]; }));
}

io::MapReadOptions read_options(const py::dict& o) {
  io::MapReadOptions r;
  io::ArchiveImportOptions& a = r.archive;
  for (auto item : o) {
    const std::string key = py::str(item.first);
    const py::handle v = item.second;
    if (key == "bins")
      a.bins = v.cast<int>();
    else if (key == "binning")
      a.binning = parse_binning(v.cast<std::string>(), "binning");
    else if (key == "lower")
      a.lower = v.cast<double>();
    else if (key == "upper")
      a.upper = v.cast<double>();
    else if (key == "descriptor_dims")
      a.descriptor_dims = v.cast<int>();
    else if (key == "reward_column")
      a.reward_column = v.cast<int>();
    else if (key == "max_merged_fraction")
      a.max_merged_fraction = v.cast<double>();
    else if (key == "max_cells")
      r.max_cells = v.cast<std::size_t>();
    else if (key == "centroids") {
      if (py::isinstance<py::str>(v) || py::isinstance(v, py::module_::import("pathlib").attr("PurePath")))
        a.centroids = io::load_centroids(py::str(v).cast<std::string>());
      else if (!v.is_none())
        a.centroids = to_points(v, "centroids");
    } else {
      throw InputError("read_map: unknown option '" + key +
                       "' (known: bins, binning, lower, upper, descriptor_dims, reward_column, "
                       "max_merged_fraction, max_cells, centroids)");
    }
  }
  return r;
}

py::dict report_dict(const io::MapReadReport& r) {
  using namespace py::literals;
  return py::dict("format"_a = io::to_string(r.format), "lines"_a = r.lines, "merged"_a = r.merged,
                  "descriptor_dims"_a = r.descriptor_dims, "genome_size"_a = r.genome_size,
                  "reward_column"_a = r.reward_column, "layout_rule"_a = r.layout_rule);
}

}  // namespace

void bind_maps(py::module_& m) {
  py::class_<PyArchive>(m, "Archive",
                        "A MAP-Elites archive (a behavior-performance map): the best genome of each cell of a grid\n"
                        "or of a CVT over the descriptor space.")
      .def_static("grid", &grid_archive, py::arg("bins"), py::arg("dims") = 0, py::arg("lower") = 0.0,
                  py::arg("upper") = 1.0, py::arg("binning") = "floor", py::arg("genome_size") = 0,
                  "An empty grid: bins per dimension (a list, or one count with dims), the range, the binning\n"
                  "('floor': intervals; 'round': cells centred on the grid points, as Sferes2).")
      .def_static("cvt", &cvt_archive, py::arg("centroids"), py::arg("lower") = 0.0, py::arg("upper") = 1.0,
                  py::arg("genome_size") = 0, "An empty CVT archive: the cells of a (K, d) array of centroids.")
      .def_property_readonly("dims", [](const PyArchive& a) { return a.archive->dims(); })
      .def_property_readonly("genome_size", [](const PyArchive& a) { return a.archive->genome_size(); })
      .def_property_readonly("cells", [](const PyArchive& a) { return a.archive->cells(); })
      .def_property_readonly("coverage", [](const PyArchive& a) { return a.archive->coverage(); })
      .def("__len__", [](const PyArchive& a) { return a.archive->size(); })
      .def_property_readonly("is_cvt", [](const PyArchive& a) { return a.archive->shape().is_cvt(); })
      .def_property_readonly("bins", [](const PyArchive& a) { return a.archive->shape().bins; })
      .def_property_readonly("binning", [](const PyArchive& a) { return to_string(a.archive->shape().binning); })
      .def_property_readonly("lower", [](const PyArchive& a) { return to_numpy(a.archive->shape().lower); })
      .def_property_readonly("upper", [](const PyArchive& a) { return to_numpy(a.archive->shape().upper); })
      .def_property_readonly("centroids",
                             [](const PyArchive& a) -> py::object {
                               if (!a.archive->shape().is_cvt()) return py::none();
                               return points_to_numpy(a.archive->shape().centroids);
                             })
      .def(
          "cell_of",
          [](const PyArchive& a, const py::handle& descriptors) {
            const Matrix d = to_points(descriptors, "descriptors", a.archive->dims());
            py::array_t<long> out(d.cols());
            for (Eigen::Index i = 0; i < d.cols(); ++i)
              out.mutable_at(i) = static_cast<long>(a.archive->cell_of(d.col(i)));
            return out;
          },
          py::arg("descriptors"), "The cell of each row of an (n, d) array.")
      .def(
          "cell_centers", [](const PyArchive& a) { return points_to_numpy(a.archive->shape().cell_centers()); },
          "The centre of every cell, a (cells, d) array (the candidates of a map prior).")
      .def(
          "insert",
          [](PyArchive& a, const py::handle& descriptor, double reward, const py::handle& genome) {
            const Vector d = to_vector(descriptor, "descriptor", a.archive->dims());
            const Vector g = to_vector(genome, "genome", a.archive->genome_size());
            return insertion_name(a.archive->insert(d, reward, g));
          },
          py::arg("descriptor"), py::arg("reward"), py::arg("genome"),
          "Keeps the genome if its cell is empty or it beats the elite: 'new', 'improved' or 'rejected'.")
      .def(
          "at", [](const PyArchive& a, std::size_t cell) { return elite_dict(a.archive->at(cell)); }, py::arg("cell"),
          "The elite of a cell as a dict (index, objective, measures, solution), or None.")
      .def("best", [](const PyArchive& a) { return elite_dict(a.archive->best()); })
      .def(
          "qd_score", [](const PyArchive& a, double offset) { return a.archive->qd_score(offset); },
          py::arg("offset") = 0.0)
      .def(
          "as_arrays", [](const PyArchive& a) { return as_arrays(*a.archive); },
          "The elites in increasing cell order: a dict of index (n,), objective (n,), measures (n, d), solution (n, "
          "g).")
      .def("copy", [](const PyArchive& a) { return PyArchive{std::make_shared<qd::GridArchive>(*a.archive)}; })
      .def("__eq__", [](const PyArchive& a, const PyArchive& b) { return *a.archive == *b.archive; })
      .def("__repr__", [](const PyArchive& a) {
        return "<mlei.Archive " + std::to_string(a.archive->size()) + " of " + std::to_string(a.archive->cells()) +
               " cells, " + std::to_string(a.archive->dims()) + "-D" + (a.archive->shape().is_cvt() ? ", CVT" : "") +
               ">";
      });

  m.def(
      "read_map",
      [](const std::filesystem::path& path, bool with_report, const py::kwargs& options) -> py::object {
        const io::MapReadOptions o = read_options(options);
        io::MapReadReport report;
        PyArchive a;
        {
          py::gil_scoped_release nogil;
          a.archive = std::make_shared<qd::GridArchive>(io::load_map(path, o, &report));
        }
        if (with_report) return py::make_tuple(a, report_dict(report));
        return py::cast(a);
      },
      py::arg("path"), py::arg("with_report") = false);
  m.def(
      "write_map",
      [](const std::filesystem::path& path, const PyArchive& a, const std::optional<std::string>& format) {
        const std::optional<io::MapFormat> f = format ? std::optional(parse_format(*format)) : std::nullopt;
        py::gil_scoped_release nogil;
        return f ? io::save_map(path, *a.archive, *f) : io::save_map(path, *a.archive);
      },
      py::arg("path"), py::arg("archive"), py::arg("format") = py::none(),
      "Writes the map (the format from the extension, or 'binary', 'text', 'sferes', 'pyribs-csv'). A CVT\n"
      "map in a format that keeps no cells (.dat, .csv) also gets its centroids file, PATH with the\n"
      "extension .centroids.dat, as `mlei map convert` writes it. Returns the paths written.");
  m.def(
      "read_centroids", [](const std::filesystem::path& path) { return points_to_numpy(io::load_centroids(path)); },
      py::arg("path"));
  m.def(
      "write_centroids",
      [](const std::filesystem::path& path, const py::handle& centroids) {
        io::save_centroids(path, to_points(centroids, "centroids"));
      },
      py::arg("path"), py::arg("centroids"));
  m.def(
      "filled_cells",
      [](const std::vector<PyArchive>& maps, bool in_all) {
        std::vector<const qd::GridArchive*> a;
        for (const PyArchive& p : maps) a.push_back(p.archive.get());
        return qd::filled_cells(a, in_all ? qd::CellsFilled::kInAll : qd::CellsFilled::kInAny);
      },
      py::arg("maps"), py::arg("in_all") = false,
      "The cells the maps fill (in any of them, or in all), in increasing order.");
  m.def(
      "within_cell_spread",
      [](const std::vector<PyArchive>& maps) {
        std::vector<const qd::GridArchive*> a;
        for (const PyArchive& p : maps) a.push_back(p.archive.get());
        return qd::within_cell_spread(a);
      },
      py::arg("maps"),
      "How much two maps' elites in one cell differ in reward: sqrt(mean (r_a - r_b)^2 / 2) over every pair\n"
      "of maps and every cell both fill. For maps built independently in one situation, the policy_spread\n"
      "of each of them (an Optimizer option): another map's gait in a cell is not this map's gait.");
  m.def(
      "shrink_to_cell_mean",
      [](const std::vector<PyArchive>& maps, double beta) {
        std::vector<const qd::GridArchive*> a;
        for (const PyArchive& p : maps) a.push_back(p.archive.get());
        std::vector<PyArchive> out;
        for (qd::GridArchive& s : experiments::shrink_to_cell_mean(a, beta))
          out.push_back(PyArchive{std::make_shared<qd::GridArchive>(std::move(s))});
        return out;
      },
      py::arg("maps"), py::arg("beta"),
      "Copies of the maps with each elite's reward r shrunk toward the mean m of the maps filling its cell:\n"
      "m + beta (r - m), beta in [0, 1]; the same gaits. For the maps of one situation, as `mlei hexapod adapt\n"
      "--shrinkage` gives MLEI's maps (docs/hexapod-experiments.md).");
}

}  // namespace mlei::python
