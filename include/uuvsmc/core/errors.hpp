/// @file
/// The error tiers beyond bad input, and the exit code of each (docs/architecture.md "Exit codes"):
///  - InputError (core/status.hpp): bad configuration, named field, value and what is allowed → ExitCode::kBadInput;
///  - IoError (here): the system failed on a file the user named (a directory that cannot be created or written,
///    a full disk): the path, the operation and the system's reason → ExitCode::kIoFailure;
///  - any other exception reaching the executable is a bug → ExitCode::kInternalError;
///  - a failed check or a run that failed numerically (RunStatus) is not an exception → ExitCode::kFailed.
#pragma once

#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace uuvsmc {

/// A failure of the system on a file the user named: the path (the user's, never a temporary name), the
/// operation ("write", "create directory", …) and the system's reason. what() is the single line
/// "cannot <operation> <path>: <reason>", e.g. "cannot write out/s1/metrics.json: Permission denied".
class IoError : public std::runtime_error {
 public:
  IoError(std::string path, std::string operation, std::string reason)
      : std::runtime_error("cannot " + operation + " " + path + ": " + reason),
        path_(std::move(path)),
        operation_(std::move(operation)),
        reason_(std::move(reason)) {}

  /// The reason is the system's text for the errno value `error_number` (as strerror gives it).
  [[nodiscard]] static IoError FromErrno(std::string path, std::string operation, int error_number) {
    return IoError(std::move(path), std::move(operation), std::generic_category().message(error_number));
  }

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& operation() const noexcept { return operation_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::string path_;
  std::string operation_;
  std::string reason_;
};

/// Exit codes of the uuvsmc executable.
enum class ExitCode : int {
  kSuccess = 0,
  kFailed = 1,         ///< a check failed (verify, tune's re-check) or a run failed numerically
  kBadInput = 2,       ///< InputError: unknown option or key, out-of-range value, missing or malformed input file
  kInconclusive = 3,   ///< reserved for a verdict that cannot be settled (a later verify mode; not used yet)
  kIoFailure = 4,      ///< IoError: the system failed to create or write an output
  kInternalError = 5,  ///< any other exception: a bug in uuvsmc
};

}  // namespace uuvsmc
