// mlei: Bayesian optimisation with automatic prior selection (MLEI), MAP-Elites and the
// hexapod simulator, over one command line.
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include "commands.hpp"
#include "mlei/core/error.hpp"

namespace {

// The library's errors name the options fields it was given (it knows no flags); a user of the
// command line is told the flag that sets the field instead.
std::string with_flags(const std::string& message) {
  static const std::vector<std::pair<std::string, std::string>> kFlags = {
      {"ArchiveImportOptions::descriptor_dims", "--descriptor-dims"},
      {"ArchiveImportOptions::reward_column", "--reward-column"},
      {"ArchiveImportOptions::max_merged_fraction", "--allow-merges"},
      {"ArchiveImportOptions::centroids", "--centroids"},
      {"ArchiveImportOptions::bins", "--bins"},
      {"ArchiveImportOptions::binning", "--binning"},
      {"ArchiveImportOptions::lower and ArchiveImportOptions::upper", "--range"},
      {"ArchiveImportOptions::lower", "--range"},
      {"ArchiveImportOptions::upper", "--range"},
  };
  return mlei::respell(message, kFlags);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mlei::cli;
  CLI::App app{
      "mlei: data-efficient direct policy search by Bayesian optimisation with automatic prior\n"
      "selection (Pautrat, Chatzilygeroudis, Mouret, ICRA 2018).\n\n"
      "Each subcommand is one job; `mlei SUBCOMMAND --help` tells its options.\n"
      "Exit codes: 0 success, 1 the job failed, 2 bad usage or bad input."};
  app.set_version_flag("--version", std::string("mlei ") + MLEI_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  // Subcommands register here.
  add_arm_command(app);
  add_hexapod_command(app);
  add_map_command(app);
  add_session_command(app);
  add_map_elites_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  } catch (const mlei::InputError& e) {
    std::fprintf(stderr, "mlei: error: %s\n", with_flags(e.what()).c_str());
    return kUsage;
  } catch (const mlei::Interrupted& e) {
    std::fprintf(stderr, "mlei: interrupted: %s\n", e.what());
    return kInterrupted;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mlei: failed: %s\n", e.what());
    return kFailure;
  }
  return kOk;
}
