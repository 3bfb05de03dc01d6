// fidseek-sim: the host simulator. Runs the unchanged mission code against the simulated world
// (run, sweep, paper, samples), stands in for the robot's devices (serve) and reports the
// firmware's run logs (report).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "algorithms/common/version.hpp"
#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/world/scenario.hpp"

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
  add_merge_command(app);
  add_paper_command(app, common);
  add_ladder_command(app, common);
  add_tilt_command(app);
  add_samples_command(app, common);
  add_serve_command(app, common);
  add_report_command(app);
  add_replay_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is a usage error, exit 2 as in
    // fidseek (firmware/README.md), not CLI11's own codes (105, 106, ...).
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const OutputError& e) {
    std::cerr << "fidseek-sim: " << e.what() << '\n';
    return 5;  // as fidseek's run-log folder error
  } catch (const fidseek::sim::ScenarioError& e) {
    std::cerr << "fidseek-sim: " << e.what() << '\n';
    return 3;  // a bad scenario file is a bad configuration, as fidseek's exit 3
  } catch (const std::exception& e) {
    std::cerr << "fidseek-sim: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "fidseek-sim: stopped by an unknown exception\n";
    return 1;
  }
  return 0;
}
