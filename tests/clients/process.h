// Child processes for the end-to-end tests: the real aura-server, aura-client, aura-load,
// aura-retarget and aura-scene programs, started with posix_spawn, their output captured in a
// log file, waited for with a bound so that a wedged program fails the test instead of
// hanging it.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace aura::testing {

class ChildProcess {
 public:
  // Starts argv[0] with stdout and stderr appended to log_path.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  // kills (SIGKILL) and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Exit code (or 128 + signal), nullopt if it is still running after `timeout`.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  void Signal(int signal) const;
  const std::string& log_path() const { return log_path_; }
  std::string Log() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string log_path_;
};

// Runs to completion; the exit code, or -1 if it outlived `timeout` (then it is killed).
int RunProgram(const std::vector<std::string>& argv, const std::string& log_path,
               std::chrono::milliseconds timeout = std::chrono::seconds(120));

// An aura-server on 127.0.0.1 with a port of the kernel's choosing (read back from its log,
// so no two tests race for a port), serving the suite's built cast.
class ServerProcess {
 public:
  explicit ServerProcess(const std::string& log_path, std::vector<std::string> extra_args = {});
  // 0 if the server did not come up (its log says why).
  int port() const { return port_; }
  std::string target() const { return "127.0.0.1:" + std::to_string(port_); }
  ChildProcess& process() { return process_; }

 private:
  ChildProcess process_;
  int port_ = 0;
};

std::string ReadFile(const std::string& path);
// A fresh, empty directory for one test under the build tree.
std::string TestDir(const std::string& name);
// The hug scene clips (a.bvh, b.bvh), authored once per build tree by aura-scene and shared.
std::vector<std::string> HugScene();

}  // namespace aura::testing
