#pragma once
// Flags that set the same bo::Options fields in every experiment command (`mlei arm`, `mlei
// hexapod adapt`), with one wording.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"

namespace mlei::cli {

/// --likelihood-weight, --prior-scale-std and --prior-offset-std, into `options`.
void add_mlei_model_flags(CLI::App& cmd, bo::Options& options);

/// --gap-stds and --gap-weights as given; apply() gives the gap prior they set over a preset's.
struct GapFlags {
  std::optional<std::vector<double>> stds;
  std::vector<double> weights;
  bo::GapPrior apply(const bo::GapPrior& preset) const;
};

/// --gap-stds and --gap-weights (bo::GapPrior; `what` says what each gap is of, `defaults` the
/// command's default values), into `flags`.
void add_gap_flags(CLI::App& cmd, GapFlags& flags, const std::string& what, const std::string& defaults);

}  // namespace mlei::cli
