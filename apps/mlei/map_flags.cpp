#include "map_flags.hpp"


namespace mlei::cli {

void add_map_emitter_flag(CLI::App& cmd, experiments::PriorMapOptions& maps) {
  cmd.add_option_function<std::string>(
         "--map-emitters",
         [&maps](const std::string& spec) { experiments::set_prior_map_emitters(maps, spec, "--map-emitters"); },
         "Emitters of the prior maps' MAP-Elites, sharing its batches of 200 (as mlei map-elites --emitters;\n"
         "default: the paper's mutation). A maps folder holds maps of one setting: give each its own --maps")
      ->default_str("mutation");
}

}  // namespace mlei::cli
