#pragma once
// Flags that set the same bo::Options fields in every experiment command (`mlei arm`, `mlei
// hexapod adapt`), with one wording.
#include <CLI/CLI.hpp>

#include "mlei/bo/optimizer.hpp"

namespace mlei::cli {

/// --likelihood-weight, --prior-scale-std and --prior-offset-std, into `options`.
void add_mlei_model_flags(CLI::App& cmd, bo::Options& options);

}  // namespace mlei::cli
