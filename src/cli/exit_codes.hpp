// The mapping from what escapes a subcommand to the executable's exit code and its one line on stderr
// (docs/architecture.md "Exit codes"; the tiers of core/errors.hpp). Header-only so that tests/cli can call it.
#pragma once

#include <exception>
#include <ostream>
#include <string>

#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::cli {

/// text on one line: line breaks become spaces, trailing spaces are dropped.
inline std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// The exit code for the exception `error` (non-null), with one line on `err`: InputError → kBadInput (2),
/// IoError → kIoFailure (4), any other exception → kInternalError (5), with a line that says so and asks for a
/// report.
inline int ExitCodeFor(const std::exception_ptr& error, std::ostream& err) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    err << "uuvsmc: " << OneLine(e.what()) << "\n";
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const IoError& e) {
    err << "uuvsmc: " << OneLine(e.what()) << "\n";
    return static_cast<int>(ExitCode::kIoFailure);
  } catch (const std::exception& e) {
    err << "uuvsmc: internal error: " << OneLine(e.what())
        << " (a bug in uuvsmc; please report it with the command line that caused it)\n";
  } catch (...) {
    err << "uuvsmc: internal error: an exception of unknown type (a bug in uuvsmc; please report it with the "
           "command line that caused it)\n";
  }
  return static_cast<int>(ExitCode::kInternalError);
}

}  // namespace uuvsmc::cli
