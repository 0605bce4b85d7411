/// @file
/// Formatting of values for messages and reports (shortest round-trip representation).
#pragma once

#include <charconv>
#include <string>

namespace uuvsmc {

/// Shortest decimal form of x that reads back to the same double ("nan", "inf" for non-finite values).
[[nodiscard]] inline std::string FormatValue(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

}  // namespace uuvsmc
