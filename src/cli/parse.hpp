// Strict parsing of CLI option values: the whole text must be a number in range, else InputError naming the
// option, the value and what is allowed.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::cli {

inline double ParseDouble(const std::string& field, const std::string& text, double lo, double hi,
                          const std::string& allowed) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value < lo || value > hi) {
    throw InputError(field, text, allowed);
  }
  return value;
}

inline std::uint64_t ParseUnsigned(const std::string& field, const std::string& text, std::uint64_t lo,
                                   std::uint64_t hi, const std::string& allowed) {
  std::uint64_t value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi) {
    throw InputError(field, text, allowed);
  }
  return value;
}

}  // namespace uuvsmc::cli
