// Status type of the import boundary. Importers read user files, so every failure is a value
// with a message the user can act on (which file, what is wrong, what to do); no exception
// leaves the io area. C++20 has no std::expected, hence the small Result below.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace aura {

// What went wrong, coarse enough to map onto a gRPC status code (in brackets).
enum class ImportErrorCode {
  kNotFound,          // the file does not exist or cannot be read        [NOT_FOUND]
  kInvalidFile,       // not parseable glTF, broken accessors, bad map file [INVALID_ARGUMENT]
  kNoSkin,            // no skinned triangle mesh, joints or weights       [FAILED_PRECONDITION]
  kUnmappedRig,       // the rig cannot be mapped onto the 52 joints       [FAILED_PRECONDITION]
  kNotClosed,         // the skin is not a closed 2-manifold after repair  [FAILED_PRECONDITION]
  kTopologyMismatch,  // a family member differs from the family template  [FAILED_PRECONDITION]
};

const char* ImportErrorCodeName(ImportErrorCode code);

struct ImportError {
  ImportErrorCode code = ImportErrorCode::kInvalidFile;
  std::string file;     // the offending file ("" when not about a file)
  std::string message;  // what is wrong and, where possible, what to do about it

  // "<file>: <message>", the form shown to users.
  std::string ToString() const { return file.empty() ? message : file + ": " + message; }
};

// Either a value or an ImportError.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}            // NOLINT: implicit by design
  Result(ImportError error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  // Preconditions: ok() for value(), !ok() for error().
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  const ImportError& error() const { return std::get<ImportError>(v_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, ImportError> v_;
};

inline const char* ImportErrorCodeName(ImportErrorCode code) {
  switch (code) {
    case ImportErrorCode::kNotFound:
      return "NOT_FOUND";
    case ImportErrorCode::kInvalidFile:
      return "INVALID_FILE";
    case ImportErrorCode::kNoSkin:
      return "NO_SKIN";
    case ImportErrorCode::kUnmappedRig:
      return "UNMAPPED_RIG";
    case ImportErrorCode::kNotClosed:
      return "NOT_CLOSED";
    case ImportErrorCode::kTopologyMismatch:
      return "TOPOLOGY_MISMATCH";
  }
  return "UNKNOWN";
}

}  // namespace aura
