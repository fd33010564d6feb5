#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

extern char** environ;

namespace lockstep::testing {

/// A mosquitto broker of a test's own on a free port of 127.0.0.1 (never the system one),
/// started from a config file in a temporary folder; stopped when it goes out of scope.
class TestBroker {
 public:
  /// Receives the broker's folder (to put files in, readable by all: mosquitto run as root
  /// reads some after dropping its privileges) and returns the listener's settings.
  using Configure = std::function<std::string(const std::filesystem::path& dir)>;

  TestBroker()
      : TestBroker([](const std::filesystem::path&) { return "allow_anonymous true\n"; }) {}
  explicit TestBroker(const Configure& configure) : port_(freePort()) {
    dir_ = std::filesystem::temp_directory_path() /
           ("lockstep-broker-" + std::to_string(getpid()) + "-" + std::to_string(port_));
    std::filesystem::create_directories(dir_);
    std::filesystem::permissions(
        dir_, std::filesystem::perms::all &
                  ~(std::filesystem::perms::group_write | std::filesystem::perms::others_write));
    const std::string listener = configure(dir_);
    std::ofstream(dir_ / "mosquitto.conf") << "listener " << port_ << " 127.0.0.1\n"
                                           << listener << "set_tcp_nodelay true\n";
    start();
  }
  ~TestBroker() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TestBroker(const TestBroker&) = delete;
  TestBroker& operator=(const TestBroker&) = delete;

  /// Starts the broker and waits until it accepts connections; false when it does not.
  bool start() {
    const std::string conf = (dir_ / "mosquitto.conf").string();
    const std::string log = (dir_ / "broker.log").string();
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const char* argv[] = {"mosquitto", "-c", conf.c_str(), nullptr};
    const int rc =
        posix_spawnp(&pid_, "mosquitto", &fa, nullptr, const_cast<char**>(argv), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
      pid_ = 0;
      return false;
    }
    for (int k = 0; k < 200; ++k) {
      if (accepts()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Stops the broker (SIGKILL: it keeps nothing, like a crash).
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = 0;
  }
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] bool running() const { return pid_ > 0; }
  /// mqtt://127.0.0.1:PORT
  [[nodiscard]] std::string url() const { return "mqtt://127.0.0.1:" + std::to_string(port_); }
  /// The broker's folder (its configuration, its log, the test's files).
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  static int freePort() {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    const int port = ntohs(a.sin_port);
    close(s);
    return port;
  }
  bool accepts() const {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port_));
    const bool ok = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(s);
    return ok;
  }

  int port_;
  std::filesystem::path dir_;
  pid_t pid_ = 0;
};

}  // namespace lockstep::testing
