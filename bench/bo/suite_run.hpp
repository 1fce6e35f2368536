#pragma once
// What every C++ runner of the BO benchmark suite shares (the formats: docs/bo-benchmarks.md):
// its command line, the design file it reads (each seed's initial points and noise draws, the
// same for every library), and the rows it writes. A runner only says how its library proposes
// the next point.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mlei/core/csv.hpp"
#include "mlei/core/types.hpp"
#include "mlei/tasks/test_functions.hpp"

namespace mlei::bench {

struct SuiteArgs {
  std::string function, design, out, method;
  int initial = 10, evaluations = 50;
  bool noisy = false;
  std::vector<std::uint64_t> seeds;  // empty: every seed of the design file
};

/// One seed's design: the initial points (in the function's units) and one standard normal draw
/// per evaluation.
struct SeedDesign {
  std::uint64_t seed = 0;
  std::vector<Vector> initial;
  std::vector<double> noise;
};

/// Reads a design file; throws InputError naming the file and line for a malformed one, or one
/// with fewer than `initial` points or `evaluations` noise draws for a seed.
std::vector<SeedDesign> read_design(const std::string& path, int dim, int initial, int evaluations);

/// One seed's evaluations, in order, as the suite records them: observe(x) evaluates x, adds the
/// design's noise draw when the run is noisy, tracks the best observed value and writes the row.
class SeedRecord {
 public:
  SeedRecord(CsvWriter& csv, const SuiteArgs& args, const std::string& library, const tasks::TestFunction& f,
             const SeedDesign& design);
  /// Records the next evaluation (`seconds`: the time its proposal took, 0 for a design point) and
  /// returns its observed value (to minimise). Throws InputError past args.evaluations.
  double observe(const Vector& x, double seconds);
  int evaluations() const { return count_; }

 private:
  CsvWriter& csv_;
  const SuiteArgs& args_;
  const std::string& library_;
  const tasks::TestFunction& f_;
  const SeedDesign& design_;
  int count_ = 0;
  double best_observed_, best_value_ = 0;
};

/// How a library runs one seed: it observes the design's args.initial points first (seconds 0),
/// then its own proposals, through `record`, up to args.evaluations.
using SeedRun = std::function<void(const tasks::TestFunction&, const SeedDesign&, SeedRecord& record)>;

/// A library's optimiser for one run with ask and tell: told every evaluation (x, observed value
/// to minimise), asked for the next point.
class SuiteOptimizer {
 public:
  virtual ~SuiteOptimizer() = default;
  virtual void tell(const Vector& x, double observed) = 0;
  virtual Vector ask() = 0;
};
using OptimizerFactory = std::function<std::unique_ptr<SuiteOptimizer>(const tasks::TestFunction&, std::uint64_t seed)>;

/// The SeedRun of an ask/tell library: the design's points, then ask (timed) and tell.
SeedRun ask_tell(const SuiteArgs& args, OptimizerFactory make);

/// Adds the suite's flags (and --method with `methods` as its choices) to `app`.
void add_suite_flags(CLI::App& app, SuiteArgs& args, const std::vector<std::string>& methods);

/// Runs every seed of the design (or args.seeds) with `run`, writing the rows of `library` to
/// args.out. Returns 0, or 2 with a message on stderr on bad input (InputError) and 1 when the
/// library fails otherwise.
int run_suite(const SuiteArgs& args, const std::string& library, const SeedRun& run);

}  // namespace mlei::bench
