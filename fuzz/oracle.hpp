// The contract every fuzz target checks (fuzz/README.md): an input either parses or raises InputError, the
// documented error for bad input (exit code 2). Any other exception is a finding: the target aborts with a line
// naming it, and libFuzzer saves the input as crash-*. Crashes, hangs (-timeout) and sanitizer reports are
// findings by themselves.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::fuzz {

/// Reports a broken contract and aborts (libFuzzer keeps the input).
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "uuvsmc fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// Runs `body`; InputError is the documented outcome for bad input, anything else escaping is a finding.
/// @returns true when body returned, false when it raised InputError.
template <class Body>
bool ParsesOrInputError(const char* target, Body&& body) {
  try {
    body();
    return true;
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string parts = e.field() + e.value() + e.allowed();
    if (what.empty() || what.find_first_of("\n\r") != std::string::npos ||
        parts.find('\0') != std::string::npos) {
      Finding(std::string(target) + ": InputError whose message is not one line (or holds a NUL): '" + what + "'");
    }
    return false;
  } catch (const std::exception& e) {
    Finding(std::string(target) + ": an exception other than InputError escaped: " + e.what());
  } catch (...) {
    Finding(std::string(target) + ": an exception of unknown type escaped");
  }
}

}  // namespace uuvsmc::fuzz
