/// @file
/// The campaign store (SQLite, docs/campaigns.md "Store"): a working database DIR/store.sqlite (WAL) that rows are
/// streamed into as samples finish, committed at least every second, and the canonical result file
/// DIR/results.sqlite rebuilt from it in index order.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;
struct sqlite3_stmt;

namespace uuvsmc::campaign {

/// The rows of table `series` (idx, BLOB: campaign/envelope.hpp EncodeSeries), ordered by idx.
using SeriesRows = std::vector<std::pair<std::int64_t, std::string>>;

/// One SQLite connection (RAII); every failure is an IoError naming `path`.
class Database {
 public:
  Database(const std::filesystem::path& path, bool create);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  void Exec(const std::string& sql);
  [[nodiscard]] sqlite3* handle() const noexcept { return db_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  /// meta(key, value) of this database: every row.
  [[nodiscard]] std::map<std::string, std::string> ReadMeta();
  /// Every row of table `samples`, ordered by idx, as JSON arrays in column order.
  [[nodiscard]] std::vector<nlohmann::json> ReadRows(std::size_t columns);
  /// Every row of table `series`, ordered by idx; empty when the database has no such table.
  [[nodiscard]] SeriesRows ReadSeries();
  [[noreturn]] void Fail(const std::string& operation) const;

 private:
  sqlite3* db_{nullptr};
  std::filesystem::path path_;
};

/// The SQL of the samples table: idx INTEGER PRIMARY KEY, then the columns (a name quoted) with their types.
[[nodiscard]] std::string SamplesTableSql(const std::vector<std::string>& columns);

/// The working store: rows are inserted as they come and committed every `commit_every` rows or once a second.
class Store {
 public:
  /// Opens (or creates) DIR/store.sqlite. `meta` is written when the store is new (with table `series` when
  /// `series`: the campaign records the envelope); for an existing one the caller compares its meta (ReadMeta) first.
  Store(const std::filesystem::path& path, const std::vector<std::string>& columns,
        const std::map<std::string, std::string>& meta, bool series = false);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;
  [[nodiscard]] std::map<std::string, std::string> ReadMeta() { return db_.ReadMeta(); }
  /// The idx of every stored row.
  [[nodiscard]] std::vector<std::int64_t> Indices();
  /// Inserts one row (a JSON array in column order) and, when `series` is not empty, its series BLOB into table
  /// `series` (in the same transaction); commits when due.
  void Insert(const nlohmann::json& row, std::string_view series = {});
  /// Commits what is pending.
  void Flush();
  [[nodiscard]] std::vector<nlohmann::json> ReadRows() { return db_.ReadRows(columns_.size()); }
  [[nodiscard]] SeriesRows ReadSeries() { return db_.ReadSeries(); }

 private:
  Database db_;
  std::vector<std::string> columns_;
  sqlite3_stmt* insert_{nullptr};
  sqlite3_stmt* insert_series_{nullptr};
  int pending_{0};
  std::chrono::steady_clock::time_point last_commit_;
};

/// Writes a fresh SQLite database at `path` (which must not exist) with table meta (`meta`, in key order) and
/// table samples (`rows`, in the order given: index order), in one transaction, no journal: the same rows give the
/// same bytes. With `series`, also table `series` (those rows, in the order given).
void WriteResultDatabase(const std::filesystem::path& path, const std::vector<std::string>& columns,
                         const std::map<std::string, std::string>& meta, const std::vector<nlohmann::json>& rows,
                         const SeriesRows* series = nullptr);

/// The rows as CSV: a header of the column names, then one line per row; numbers in shortest round-trip form
/// (integers as integers), null empty, text quoted when it holds a comma, a quote or a line break.
[[nodiscard]] std::string ResultsCsv(const std::vector<std::string>& columns, const std::vector<nlohmann::json>& rows);

}  // namespace uuvsmc::campaign
