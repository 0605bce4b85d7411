#include "csv.hpp"

#include <charconv>
#include <limits>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::report {
namespace {

[[noreturn]] void BadRow(const std::string& display, std::size_t line, const std::string& what) {
  throw InputError(display, "line " + std::to_string(line), what);
}

/// The lines of `text`, each without its newline; a last line without a newline is refused (truncated file).
std::vector<std::string_view> Lines(std::string_view text, const std::string& display) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) {
      BadRow(display, lines.size() + 1, "a complete row ending in a newline (the file is truncated)");
    }
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  if (lines.size() < 2) throw InputError(display, "(empty)", "a CSV file with a header row and at least one row");
  return lines;
}

}  // namespace

const std::vector<double>* NumericTable::Find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &columns[i];
  }
  return nullptr;
}

const std::vector<double>& NumericTable::Get(const std::string& name, const std::string& display) const {
  if (const std::vector<double>* c = Find(name)) return *c;
  throw InputError(display, name, "a trajectory.csv with the column " + name + " (docs/outputs.md)");
}

NumericTable ParseNumericCsv(std::string_view text, const std::string& display) {
  const std::vector<std::string_view> lines = Lines(text, display);
  NumericTable t;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = lines[0].find(',', begin);
    t.names.emplace_back(lines[0].substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  const std::size_t width = t.names.size();
  t.rows = lines.size() - 1;
  t.columns.assign(width, std::vector<double>(t.rows));
  for (std::size_t r = 0; r < t.rows; ++r) {
    const std::string_view line = lines[r + 1];
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    for (std::size_t c = 0; c < width; ++c) {
      const char* field_end = p;
      while (field_end < end && *field_end != ',') ++field_end;
      double value = std::numeric_limits<double>::quiet_NaN();
      if (field_end != p) {
        const auto [ptr, ec] = std::from_chars(p, field_end, value);
        if (ec != std::errc() || ptr != field_end) {
          BadRow(display, r + 2, "a number in column " + t.names[c] + " (found \"" +
                                     std::string(p, static_cast<std::size_t>(field_end - p)) + "\")");
        }
      }
      t.columns[c][r] = value;
      if (c + 1 < width) {
        if (field_end == end) {
          BadRow(display, r + 2, "a row of " + std::to_string(width) + " fields like the header (it has " +
                                     std::to_string(c + 1) + ")");
        }
        p = field_end + 1;
      } else if (field_end != end) {
        BadRow(display, r + 2, "a row of " + std::to_string(width) + " fields like the header (it has more)");
      }
    }
  }
  return t;
}

int TextTable::Index(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

TextTable ParseTextCsv(std::string_view text, const std::string& display) {
  if (text.empty() || text.back() != '\n') {
    std::size_t line = 1;
    for (const char ch : text) line += ch == '\n' ? 1 : 0;
    BadRow(display, line, "a complete row ending in a newline (the file is truncated)");
  }
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  std::size_t line = 1;
  std::size_t record_line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      record.push_back(std::move(field));
      field.clear();
    } else if (ch == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      record.push_back(std::move(field));
      field.clear();
      if (!records.empty() && record.size() != records.front().size()) {
        BadRow(display, record_line, "a row of " + std::to_string(records.front().size()) +
                                         " fields like the header (it has " + std::to_string(record.size()) + ")");
      }
      records.push_back(std::move(record));
      record.clear();
      ++line;
      record_line = line;
    } else {
      field += ch;
    }
  }
  if (quoted) BadRow(display, record_line, "a closing quote (the file is truncated)");
  if (records.size() < 2) throw InputError(display, "(empty)", "a CSV file with a header row and at least one row");
  TextTable t;
  t.names = std::move(records.front());
  t.rows.assign(std::make_move_iterator(records.begin() + 1), std::make_move_iterator(records.end()));
  return t;
}

}  // namespace uuvsmc::report
