#include "core/io/import_status.h"

#include <string>

#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"

namespace aura {
namespace {

constexpr char kPayloadUrl[] = "type.aura/aura.io.ImportFailure";

struct FailureInfo {
  ImportFailure failure;
  absl::StatusCode code;
  const char* name;
};

constexpr FailureInfo kFailures[] = {
    {ImportFailure::kNotFound, absl::StatusCode::kNotFound, "NOT_FOUND"},
    {ImportFailure::kInvalidFile, absl::StatusCode::kInvalidArgument, "INVALID_FILE"},
    {ImportFailure::kNoSkin, absl::StatusCode::kFailedPrecondition, "NO_SKIN"},
    {ImportFailure::kUnmappedRig, absl::StatusCode::kFailedPrecondition, "UNMAPPED_RIG"},
    {ImportFailure::kNotClosed, absl::StatusCode::kFailedPrecondition, "NOT_CLOSED"},
    {ImportFailure::kTopologyMismatch, absl::StatusCode::kFailedPrecondition, "TOPOLOGY_MISMATCH"},
};

// Debian's Abseil has its own string_view; std::string_view does not convert implicitly.
absl::string_view Av(std::string_view s) { return {s.data(), s.size()}; }

}  // namespace

absl::Status ImportError(ImportFailure failure, std::string_view file, std::string_view message) {
  const FailureInfo& info = kFailures[static_cast<int>(failure)];
  absl::Status status(
      info.code, file.empty() ? std::string(message) : absl::StrCat(Av(file), ": ", Av(message)));
  status.SetPayload(kPayloadUrl, absl::Cord(info.name));
  return status;
}

std::optional<ImportFailure> ImportFailureOf(const absl::Status& status) {
  const auto payload = status.GetPayload(kPayloadUrl);  // absl::optional<absl::Cord>
  if (!payload) return std::nullopt;
  for (const FailureInfo& info : kFailures) {
    if (*payload == info.name) return info.failure;
  }
  return std::nullopt;
}

}  // namespace aura
