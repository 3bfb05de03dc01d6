// fidseek-sim: the host simulator. Runs the unchanged mission code against the simulated world
// (run, sweep, paper, samples) and stands in for the robot's devices (serve).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "algorithms/common/version.hpp"
#include "simulation/cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace fidseek::sim::cli;
  CLI::App app{"fidseek-sim: simulated world, experiments and device emulators for fidseek"};
  app.set_version_flag("--version", std::string("fidseek-sim ") + fidseek::version_string());
  app.require_subcommand(1);
  CommonOptions common;
  app.add_option("--scenario", common.scenario,
                 "scenario TOML file (default: the paper's, simulation/scenarios/paper.toml)")
      ->check(CLI::ExistingFile);
  add_run_command(app, common);
  add_sweep_command(app, common);
  add_paper_command(app, common);
  add_samples_command(app, common);
  add_serve_command(app, common);
  add_replay_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "fidseek-sim: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "fidseek-sim: stopped by an unknown exception\n";
    return 1;
  }
  return 0;
}
