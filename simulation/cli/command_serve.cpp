// fidseek-sim serve: the robot's devices on this host, for the unchanged firmware or any program
// written for the hardware: an ARCOS controller and a Dynamixel bus on pseudo-terminals and the
// sensor line on a Unix-domain socket. Prints the device paths as one JSON object on stdout,
// then serves until SIGINT or SIGTERM.
//
// The devices run on their own simple models here (a unicycle base, MX servos moving toward
// their goals, a sensor line that stays off); the simulated world stands behind them once the
// software-in-the-loop link lands.
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>

#include "simulation/cli/commands.hpp"
#include "simulation/emulators/dynamixel/dynamixel_emulator.hpp"
#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/emulators/pioneer/unicycle_base.hpp"
#include "simulation/emulators/sensor/sensor_line_server.hpp"
#include "simulation/experiment/json_writer.hpp"

namespace fidseek::sim::cli {

namespace {

volatile std::sig_atomic_t g_stop = 0;

void request_stop(int) { g_stop = 1; }

struct ServeOptionsCli {
  std::string link_dir;  // stable symlinks pioneer, cyton (and the socket) live here if set
  std::string sensor_socket = "/tmp/fidseek-sensor.sock";
  double duration_s = 0.0;  // 0: until interrupted
};

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

double monotonic_seconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

void add_serve_command(CLI::App& app, const CommonOptions& /*common*/) {
  auto options = std::make_shared<ServeOptionsCli>();
  CLI::App* serve = app.add_subcommand(
      "serve", "Emulate the Pioneer, the Cyton bus and the sensor line until interrupted");
  serve
      ->add_option("--link-dir", options->link_dir,
                   "also create stable links pioneer and cyton (and sensor.sock) in this folder")
      ->check(CLI::ExistingDirectory);
  serve
      ->add_option("--sensor-socket", options->sensor_socket,
                   "Unix-domain socket path of the sensor line")
      ->capture_default_str();
  serve->add_option("--duration", options->duration_s, "stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  serve->callback([options] {
    install_stop_handlers();
    ArcosEmulatorConfig pioneer_config;
    std::string sensor_path = options->sensor_socket;
    if (!options->link_dir.empty()) {
      pioneer_config.link_path = options->link_dir + "/pioneer";
      sensor_path = options->link_dir + "/sensor.sock";
    }
    UnicycleBase base;
    ArcosEmulator pioneer(base, pioneer_config);
    dynamixel::DynamixelEmulator cyton;
    if (!options->link_dir.empty()) {
      cyton.link_to(options->link_dir + "/cyton");
    }
    SensorLineServer sensor(sensor_path);
    pioneer.start();
    cyton.start();

    {
      JsonWriter json(std::cout, false);
      json.begin_object();
      json.key("pioneer").value(pioneer.port_path());
      json.key("cyton").value(options->link_dir.empty() ? cyton.port()
                                                        : options->link_dir + "/cyton");
      json.key("sensor").value(sensor.path());
      json.key("pioneer_baud").value(9600);
      json.key("cyton_baud").value(1000000);
      json.key("world").value("device models");
      json.end_object();
      std::cout << std::flush;
    }

    const double start = monotonic_seconds();
    while (g_stop == 0) {
      sensor.service(SensorLineServer::monotonic_now_ns(), 10);
      if (options->duration_s > 0.0 && monotonic_seconds() - start >= options->duration_s) {
        break;
      }
    }
    cyton.stop();
    pioneer.stop();
    std::cerr << "fidseek-sim serve: stopped\n";
  });
}

}  // namespace fidseek::sim::cli
