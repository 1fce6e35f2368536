#include "suite_run.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"

namespace mlei::bench {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double number(const std::string& text, const std::string& where) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(where + ": '" + text + "' is not a number");
}

}  // namespace

std::vector<SeedDesign> read_design(const std::string& path, int dim, int initial, int evaluations) {
  std::ifstream in(path);
  require(static_cast<bool>(in), "design file " + path + ": cannot open it");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  require(header.size() == static_cast<std::size_t>(3 + dim) && header[0] == "seed" && header[1] == "index" &&
              header[2] == "noise",
          "design file " + path + ": the header must be seed,index,noise,x0..x" + std::to_string(dim - 1));
  std::map<std::uint64_t, SeedDesign> by_seed;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string where = path + " line " + std::to_string(n);
    const std::vector<std::string> f = split(line);
    require(f.size() == header.size(),
            where + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    SeedDesign& d = by_seed[static_cast<std::uint64_t>(number(f[0], where))];
    d.seed = static_cast<std::uint64_t>(number(f[0], where));
    const int index = static_cast<int>(number(f[1], where));
    require(index == static_cast<int>(d.noise.size()), where + ": index " + std::to_string(index) + " out of order");
    d.noise.push_back(number(f[2], where));
    if (f[3].empty()) continue;
    Vector x(dim);
    for (int j = 0; j < dim; ++j) x[j] = number(f[3 + static_cast<std::size_t>(j)], where);
    require(index == static_cast<int>(d.initial.size()), where + ": a design point after an empty row");
    d.initial.push_back(x);
  }
  std::vector<SeedDesign> out;
  for (auto& [seed, d] : by_seed) {
    require(static_cast<int>(d.initial.size()) >= initial && static_cast<int>(d.noise.size()) >= evaluations,
            "design file " + path + ": seed " + std::to_string(seed) + " has " + std::to_string(d.initial.size()) +
                " points and " + std::to_string(d.noise.size()) + " noise draws; the run needs " +
                std::to_string(initial) + " and " + std::to_string(evaluations));
    out.push_back(std::move(d));
  }
  return out;
}

void add_suite_flags(CLI::App& app, SuiteArgs& a, const std::vector<std::string>& methods) {
  app.add_option("--function", a.function, "Test function (mlei::tasks::test_functions)")->required();
  app.add_option("--design", a.design, "Design file: each seed's initial points and noise draws")->required();
  app.add_option("--initial", a.initial, "Initial design points before the library proposes")->capture_default_str();
  app.add_option("--evaluations", a.evaluations, "Evaluations per run, the initial ones included")
      ->capture_default_str();
  app.add_option("--noisy", a.noisy, "1: observe f + noise_std x the design's noise draw")->capture_default_str();
  app.add_option("--seeds", a.seeds, "Seeds to run (default: every seed of the design)")->delimiter(',');
  app.add_option("--method", a.method, "What the library runs")->check(CLI::IsMember(methods))->default_val(methods[0]);
  app.add_option("--out", a.out, "Output CSV")->required();
}

SeedRecord::SeedRecord(CsvWriter& csv, const SuiteArgs& args, const std::string& library, const tasks::TestFunction& f,
                       const SeedDesign& design)
    : csv_(csv),
      args_(args),
      library_(library),
      f_(f),
      design_(design),
      best_observed_(std::numeric_limits<double>::infinity()) {}

double SeedRecord::observe(const Vector& x, double seconds) {
  require(count_ < args_.evaluations,
          "the library asked for more than --evaluations " + std::to_string(args_.evaluations) + " evaluations");
  const double value = f_(x);
  const double noise = args_.noisy ? f_.noise_std() * design_.noise[static_cast<std::size_t>(count_)] : 0.0;
  const double observed = value + noise;
  if (observed < best_observed_) best_observed_ = observed, best_value_ = value;
  ++count_;
  csv_.row({library_, args_.method, f_.name(), args_.noisy ? "1" : "0", std::to_string(design_.seed),
            std::to_string(count_), CsvWriter::number(value), CsvWriter::number(observed),
            CsvWriter::number(best_value_), CsvWriter::number(best_value_ - f_.minimum()), CsvWriter::number(seconds)});
  return observed;
}

SeedRun ask_tell(const SuiteArgs& args, OptimizerFactory make) {
  return [&args, make = std::move(make)](const tasks::TestFunction& f, const SeedDesign& d, SeedRecord& record) {
    std::unique_ptr<SuiteOptimizer> opt = make(f, d.seed);
    for (int i = 0; i < args.initial; ++i)
      opt->tell(d.initial[static_cast<std::size_t>(i)], record.observe(d.initial[static_cast<std::size_t>(i)], 0.0));
    while (record.evaluations() < args.evaluations) {
      const auto start = std::chrono::steady_clock::now();
      const Vector x = opt->ask();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      opt->tell(x, record.observe(x, seconds));
    }
  };
}

int run_suite(const SuiteArgs& a, const std::string& library, const SeedRun& run) {
  try {
    const tasks::TestFunction& f = tasks::test_function(a.function);
    require(a.initial >= 1 && a.evaluations > a.initial, "--evaluations must exceed --initial >= 1");
    std::vector<SeedDesign> designs = read_design(a.design, f.dim(), a.initial, a.evaluations);
    if (!a.seeds.empty()) {
      std::vector<SeedDesign> chosen;
      for (std::uint64_t s : a.seeds) {
        bool found = false;
        for (const SeedDesign& d : designs)
          if (d.seed == s) chosen.push_back(d), found = true;
        require(found, "design file " + a.design + " has no seed " + std::to_string(s));
      }
      designs = chosen;
    }
    std::ofstream out(a.out);
    require(static_cast<bool>(out), "--out " + a.out + ": cannot write it");
    CsvWriter csv(out, {"library", "method", "function", "noisy", "seed", "evaluation", "value", "observed",
                        "best_value", "regret", "seconds"});
    for (const SeedDesign& d : designs) {
      SeedRecord record(csv, a, library, f, d);
      run(f, d, record);
      require(record.evaluations() == a.evaluations, library + " made " + std::to_string(record.evaluations()) +
                                                         " evaluations for seed " + std::to_string(d.seed) +
                                                         ", not --evaluations " + std::to_string(a.evaluations));
      out.flush();
    }
    require(static_cast<bool>(out), "--out " + a.out + ": error writing it");
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s failed: %s\n", library.c_str(), e.what());
    return 1;
  }
}

}  // namespace mlei::bench
