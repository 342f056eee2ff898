#include "server/builtin_cast.h"

#include <chrono>

#include <spdlog/spdlog.h>

#include "core/character/cast_builder.h"

namespace aura::server {

absl::Status BuildBuiltInCast(const std::string& dir) {
  const auto start = std::chrono::steady_clock::now();
  auto progress = [start](std::string_view message) {
    spdlog::info("cast build [{:6.1f} s] {}",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                 message);
  };
  absl::StatusOr<BuiltFamily> built = aura::BuildBuiltInCast(AuraOptions{}, progress);
  if (!built.ok()) return built.status();
  absl::StatusOr<nlohmann::json> summary = SaveFamily(*built, dir);
  if (!summary.ok()) return summary.status();
  progress("saved " + std::to_string(built->members.size() + 1) + " characters in " + dir);
  return absl::OkStatus();
}

}  // namespace aura::server
