// Built when mlei has no MPI (MLEI_WITH_MPI=OFF).
#include "map_elites_distributed.hpp"
#include "mlei/core/error.hpp"

namespace mlei::cli {

bool run_over_mpi(const qd::Evaluator&, int, std::size_t, const std::function<void(const qd::BatchEvaluator&, int)>&) {
  throw InputError("--mpi: this mlei was built without MPI; rebuild with -DMLEI_WITH_MPI=ON "
                   "(needs libopenmpi-dev, see scripts/setup.sh)");
}

}  // namespace mlei::cli
