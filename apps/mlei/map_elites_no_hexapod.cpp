// Built when mlei has no hexapod simulator (MLEI_WITH_HEXAPOD=OFF).
#include "map_elites_task.hpp"
#include "mlei/core/error.hpp"

namespace mlei::cli {

MapElitesTask make_hexapod_task(const MapElitesTaskArgs&) {
  throw InputError("--task hexapod: this mlei was built without the hexapod simulator; rebuild with "
                   "-DMLEI_WITH_HEXAPOD=ON (needs libmujoco-dev, see scripts/setup.sh)");
}

}  // namespace mlei::cli
