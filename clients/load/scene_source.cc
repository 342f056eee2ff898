#include "clients/load/scene_source.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "absl/strings/str_cat.h"

extern char** environ;

namespace aura::load {
namespace {

namespace fs = std::filesystem;

std::string ToolBesideSelf(const std::string& name) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? name : (self.parent_path() / name).string();
}

// Runs argv to completion; its output goes to our stderr so progress stays visible.
absl::Status Run(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return absl::NotFoundError(absl::StrCat("cannot run ", argv[0]));
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return absl::InternalError(absl::StrCat(argv[0], " failed (status ", status, ")"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::array<std::string, 2>> SceneClips(const SceneRequest& request) {
  const std::string name = absl::StrCat(request.kind, "-", request.fps, "fps");
  const fs::path dir = fs::path(request.cache_dir) / name;
  const std::array<std::string, 2> clips = {(dir / "a.bvh").string(), (dir / "b.bvh").string()};
  if (fs::exists(clips[0]) && fs::exists(clips[1])) return clips;

  // Generate into a scratch directory and rename, so that an interrupted run or two loads
  // started together never leave a half-written pair in the cache.
  std::error_code ec;
  fs::create_directories(request.cache_dir, ec);
  const fs::path scratch = fs::path(request.cache_dir) / absl::StrCat(".", name, ".", getpid());
  std::vector<std::string> argv = {
      request.scene_tool.empty() ? ToolBesideSelf("aura-scene") : request.scene_tool,
      "--kind", request.kind, "--out", scratch.string(), "--seconds",
      absl::StrCat(request.seconds), "--fps", absl::StrCat(request.fps)};
  if (!request.assets_dir.empty()) {
    argv.push_back("--assets");
    argv.push_back(request.assets_dir);
  }
  std::fprintf(stderr, "aura-load: authoring the %s scene with %s\n", name.c_str(),
               argv[0].c_str());
  if (absl::Status s = Run(argv); !s.ok()) return s;
  fs::rename(scratch, dir, ec);
  if (ec && !(fs::exists(clips[0]) && fs::exists(clips[1]))) {
    return absl::UnavailableError(absl::StrCat("cannot move the scene into ", dir.string(), ": ",
                                               ec.message()));
  }
  fs::remove_all(scratch, ec);
  return clips;
}

}  // namespace aura::load
