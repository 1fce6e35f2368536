#include "map_flags.hpp"

#include "mlei/qd/emitter.hpp"
#include "mlei/tasks/hexapod/repertoire.hpp"

namespace mlei::cli {

void add_map_emitter_flag(CLI::App& cmd, experiments::PriorMapOptions& maps) {
  cmd.add_option_function<std::string>(
         "--map-emitters",
         [&maps](const std::string& spec) {
           qd::MapElitesOptions& o = maps.map_elites;
           o.emitters = qd::parse_emitters(spec, "--map-emitters");
           o.archive_learning_rate = qd::default_archive_learning_rate(o.emitters);
           o.threshold_min = tasks::hexapod::kRewardLowerBound;
         },
         "Emitters of the prior maps' MAP-Elites, sharing its batches of 200 (as mlei map-elites --emitters;\n"
         "default: the paper's mutation). A maps folder holds maps of one setting: give each its own --maps")
      ->default_str("mutation");
}

}  // namespace mlei::cli
