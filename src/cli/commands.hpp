// Entry point of `uuvsmc verify` (the other subcommands are declared in app.hpp), called by main.cpp.
#pragma once

#include <ostream>
#include <string>

namespace uuvsmc::cli {

/// `uuvsmc verify [--gains FILE] [--json]`: every hypothesis of the paper's proofs for the gains in FILE (the
/// paper's gains when gains_path_or_empty is empty), as a table or, with json, as
///   { "all_hold": bool, "checks": [ { "id", "dof", "equation", "required", "holds", "value", "margin",
///     "certified", "certificate", "note" } ], "bounds": [ … ], … }
/// on `out`. @returns 0 when every required check holds, 1 otherwise.
/// @throws InputError for an unreadable or invalid gains file, or one whose controller is not fstsmc or whose
///         observer is not eshsmo (the CLI maps it to exit code 2).
int RunVerifyCommand(const std::string& gains_path_or_empty, bool json, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli
