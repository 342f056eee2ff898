// Errors of the import boundary, as absl::Status. Importers read user files, so every failure
// is a status whose message the user can act on: "<file>: <what is wrong, what to do>". No
// exception leaves the io area.
//
// Codes: a missing or unreadable file is NOT_FOUND; a file that is not valid glTF, has broken
// accessors, or a bad map file is INVALID_ARGUMENT; a readable file that cannot be imported
// as a character is FAILED_PRECONDITION. Which of the latter it is (no skin, an unmappable
// rig, an open skin, a family member of another topology) is carried as a payload
// (ImportFailureOf), for callers that react to one of them.
#pragma once

#include <optional>
#include <string_view>

#include "absl/status/status.h"

namespace aura {

enum class ImportFailure {
  kNotFound,          // the file does not exist or cannot be read        [NOT_FOUND]
  kInvalidFile,       // not parseable glTF, broken accessors, bad map file [INVALID_ARGUMENT]
  kNoSkin,            // no skinned triangle mesh, joints or weights       [FAILED_PRECONDITION]
  kUnmappedRig,       // the rig cannot be mapped onto the 52 joints       [FAILED_PRECONDITION]
  kNotClosed,         // the skin is not a closed 2-manifold after repair  [FAILED_PRECONDITION]
  kTopologyMismatch,  // a family member differs from the family template  [FAILED_PRECONDITION]
};

// The status for `failure`: its code, the message "<file>: <message>" ("<message>" when
// `file` is empty) and the failure as payload.
absl::Status ImportError(ImportFailure failure, std::string_view file, std::string_view message);

// The failure an ImportError carries; nullopt for an OK status or one made elsewhere.
std::optional<ImportFailure> ImportFailureOf(const absl::Status& status);

}  // namespace aura
