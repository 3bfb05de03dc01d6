// fidseek-sim replay RUN_DIR: a run folder's logged inputs stepped through the unchanged mission
// (firmware/run_replay.hpp does the work) and the events compared with the logged ones.
// Prints one line; exit 0 = the same events, 1 = they differ (the first difference is printed),
// 2 = the folder cannot be replayed (the reason names the file and line).
#include <iostream>
#include <memory>
#include <string>

#include "firmware/run_replay.hpp"
#include "simulation/cli/commands.hpp"

namespace fidseek::sim::cli {

void add_replay_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* replay = app.add_subcommand(
      "replay",
      "Re-run a run folder's logged inputs through the mission; exit 0 if the events match");
  replay->add_option("RUN_DIR", *folder, "run folder (events.log, config.toml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  replay->callback([folder] {
    firmware::ReplayReport r;
    try {
      r = firmware::replay_run_folder(*folder);
    } catch (const firmware::ReplayError& e) {
      std::cerr << "fidseek-sim replay: " << e.what() << '\n';
      throw CLI::RuntimeError(2);
    }
    std::cout << "replay: " << r.method << ", " << r.inputs_stepped << " inputs stepped up to "
              << r.stopped_at << "; " << r.recorded_events << " events logged, "
              << r.replayed_events << " replayed: " << (r.events_match ? "the same" : "DIFFERENT")
              << '\n';
    if (!r.events_match) {
      std::cout << "replay: first difference: " << r.first_difference << '\n';
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace fidseek::sim::cli
