#include "tests/clients/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "clients/load/scene_source.h"

extern char** environ;

namespace aura::testing {
namespace fs = std::filesystem;

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path)
    : log_path_(log_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // The test runner may block signals (gtest does not, but ctest's children inherit masks);
  // the child must see SIGTERM.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  if (posix_spawn(&pid_, args[0], &actions, &attr, args.data(), environ) != 0) pid_ = -1;
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !reaped_) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

std::optional<int> ChildProcess::Wait(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return 127;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (std::chrono::steady_clock::now() > until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ChildProcess::Signal(int signal) const {
  if (pid_ > 0 && !reaped_) kill(pid_, signal);
}

std::string ChildProcess::Log() const { return ReadFile(log_path_); }

int RunProgram(const std::vector<std::string>& argv, const std::string& log_path,
               std::chrono::milliseconds timeout) {
  ChildProcess child(argv, log_path);
  std::optional<int> code = child.Wait(timeout);
  return code ? *code : -1;
}

ServerProcess::ServerProcess(const std::string& log_path, std::vector<std::string> extra_args)
    : process_(
          [&] {
            std::vector<std::string> argv = {AURA_SERVER_BIN, "--listen", "127.0.0.1:0",
                                             "--assets", AURA_TEST_CAST_DIR, "--no-build-cast",
                                             "--threads", "2", "--stats-interval-s", "0",
                                             "--shutdown-grace-s", "2"};
            argv.insert(argv.end(), extra_args.begin(), extra_args.end());
            return argv;
          }(),
          log_path) {
  // Loading the cast takes a few seconds on a busy machine; the log names the bound port.
  const std::regex listening("listening on port ([0-9]+)");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    std::smatch m;
    const std::string log = ReadFile(log_path);
    if (std::regex_search(log, m, listening)) {
      port_ = std::stoi(m[1]);
      return;
    }
    if (process_.Wait(std::chrono::milliseconds(0))) return;  // exited: port stays 0
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string TestDir(const std::string& name) {
  const fs::path dir = fs::path(AURA_CLIENTS_TEST_WORK_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::vector<std::string> HugScene() {
  aura::load::SceneRequest request;
  request.kind = "hug";
  request.seconds = 1;
  request.cache_dir = std::string(AURA_CLIENTS_TEST_WORK_DIR) + "/scenes";
  request.assets_dir = AURA_TEST_CAST_DIR;
  request.scene_tool = AURA_SCENE_BIN;
  absl::StatusOr<std::array<std::string, 2>> clips = aura::load::SceneClips(request);
  if (!clips.ok()) return {};
  return {(*clips)[0], (*clips)[1]};
}

}  // namespace aura::testing
