// CSV readers of the report (docs/report.md): trajectory.csv as numbers (fast path, no quoting), results.csv of a
// campaign as text (RFC 4180 quoting: fail_state holds JSON). Every malformed or truncated row is bad input naming
// the file and the line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace uuvsmc::report {

/// A CSV of numbers, column-major. An empty field or `nan` is NaN.
struct NumericTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t rows{0};
  /// The column `name`, or nullptr.
  [[nodiscard]] const std::vector<double>* Find(const std::string& name) const;
  /// The column `name`. @throws InputError(display, name, …) when it is missing.
  [[nodiscard]] const std::vector<double>& Get(const std::string& name, const std::string& display) const;
};

/// @throws InputError(display, "line N", …) for a row with a field count other than the header's, a field that is
/// not a number, or a last line without its newline (a truncated file); InputError(display, "(empty)", …) for a
/// file without a header and one row.
[[nodiscard]] NumericTable ParseNumericCsv(std::string_view text, const std::string& display);

/// A CSV of text fields, row-major (the header apart).
struct TextTable {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  [[nodiscard]] int Index(const std::string& name) const;  ///< −1 when missing
};

/// @throws InputError as ParseNumericCsv (an unterminated quote too).
[[nodiscard]] TextTable ParseTextCsv(std::string_view text, const std::string& display);

}  // namespace uuvsmc::report
