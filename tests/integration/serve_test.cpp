// `fidseek-sim serve` as a separate process, reached the way the firmware reaches the robot:
// its JSON line names the devices, the Pioneer driver connects through SerialPort on the
// pseudo-terminal, drives, and sees odometry advance.

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "drivers/pioneer/pioneer_client.hpp"

#ifndef FIDSEEK_SIM_PATH
#error "FIDSEEK_SIM_PATH must name the fidseek-sim binary"
#endif

namespace {

// Starts `fidseek-sim serve` and reads its first stdout line.
struct ServeProcess {
  pid_t pid = -1;
  std::string json;

  ServeProcess() {
    int out[2];
    REQUIRE(pipe(out) == 0);
    pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      execl(FIDSEEK_SIM_PATH, FIDSEEK_SIM_PATH, "serve", "--duration", "60", "--sensor-socket",
            "/tmp/fidseek-serve-test.sock", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    pollfd pfd{out[0], POLLIN, 0};
    char c = 0;
    while (poll(&pfd, 1, 10000) == 1 && read(out[0], &c, 1) == 1 && c != '\n') {
      json += c;
    }
    close(out[0]);
  }
  ~ServeProcess() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
    }
  }
  // The string value of "key" in the one-line JSON object.
  [[nodiscard]] std::string field(const std::string& key) const {
    const std::string marker = "\"" + key + "\":\"";
    const std::size_t at = json.find(marker);
    if (at == std::string::npos) {
      return {};
    }
    const std::size_t start = at + marker.size();
    return json.substr(start, json.find('"', start) - start);
  }
};

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SCENARIO("fidseek-sim serve hands out devices the unchanged Pioneer driver can drive") {
  ServeProcess serve;
  const std::string pioneer = serve.field("pioneer");
  INFO("serve printed: " << serve.json);
  REQUIRE(pioneer.rfind("/dev/pts/", 0) == 0);
  REQUIRE(serve.field("cyton").rfind("/dev/pts/", 0) == 0);
  REQUIRE(serve.field("sensor") == "/tmp/fidseek-serve-test.sock");

  fidseek::drivers::PioneerConfig config;
  config.set_device(pioneer.c_str());
  fidseek::drivers::PioneerClient client(config);
  client.start();
  const double deadline = now_s() + 10.0;
  while (client.state() != fidseek::drivers::PioneerState::kConnected && now_s() < deadline) {
    static_cast<void>(client.step(now_s()));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(client.state() == fidseek::drivers::PioneerState::kConnected);

  WHEN("the base is driven at 0.2 m/s for 2 s") {
    REQUIRE(client.drive(0.2, 0.0) == fidseek::drivers::CommandStatus::kSent);
    const double start_x = client.odometry().base.x_m;
    const double until = now_s() + 2.0;
    while (now_s() < until) {
      static_cast<void>(client.step(now_s()));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    THEN("odometry has advanced by roughly speed x time (less the 0.3 m/s^2 ramp)") {
      // 2 s at 0.2 m/s after a 0.67 s ramp: 0.4 - 0.067 = 0.333 m, one 0.1 s SIP of slack.
      const double travelled = client.odometry().base.x_m - start_x;
      REQUIRE(travelled > 0.333 - 0.03);
      REQUIRE(travelled < 0.4 + 0.01);
    }
    client.shutdown();
  }
}
