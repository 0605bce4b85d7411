#include "uuvsmc/campaign/store.hpp"

#include <sqlite3.h>

#include <fmt/format.h>

#include "uuvsmc/core/errors.hpp"

namespace uuvsmc::campaign {

namespace {

/// `text` between double quotes, each inner quote doubled (an SQL identifier, a CSV cell).
std::string Quote(const std::string& text) {
  std::string q;
  q.reserve(text.size() + 2);
  q.push_back('"');
  for (const char c : text) {
    if (c == '"') q.push_back('"');
    q.push_back(c);
  }
  q.push_back('"');
  return q;
}

bool IsIntegerColumn(const std::string& name) {
  return name == "idx" || name == "point" || name == "k" || name == "bound_ok";
}
bool IsTextColumn(const std::string& name) { return name == "status" || name == "message" || name == "fail_state"; }

void Bind(Database& db, sqlite3_stmt* st, int i, const nlohmann::json& v) {
  int rc = SQLITE_OK;
  if (v.is_null()) {
    rc = sqlite3_bind_null(st, i);
  } else if (v.is_number_integer()) {
    rc = sqlite3_bind_int64(st, i, v.get<std::int64_t>());
  } else if (v.is_number()) {
    rc = sqlite3_bind_double(st, i, v.get<double>());
  } else {
    const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    rc = sqlite3_bind_text(st, i, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  if (rc != SQLITE_OK) db.Fail("bind a value in");
}

sqlite3_stmt* Prepare(Database& db, const std::string& sql) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &st, nullptr) != SQLITE_OK) db.Fail("prepare a statement on");
  return st;
}

std::string InsertSql(const std::string& table, std::size_t columns) {
  std::string sql = "INSERT INTO " + table + " VALUES (";
  for (std::size_t i = 0; i < columns; ++i) sql += i == 0 ? "?" : ", ?";
  return sql + ")";
}

void InsertRow(Database& db, sqlite3_stmt* st, const nlohmann::json& row) {
  sqlite3_reset(st);
  for (std::size_t i = 0; i < row.size(); ++i) Bind(db, st, static_cast<int>(i + 1), row[i]);
  if (sqlite3_step(st) != SQLITE_DONE) db.Fail("insert a row into");
}

void WriteMeta(Database& db, const std::map<std::string, std::string>& meta) {
  db.Exec("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  sqlite3_stmt* st = Prepare(db, "INSERT INTO meta VALUES (?, ?)");
  for (const auto& [k, v] : meta) {
    sqlite3_reset(st);
    sqlite3_bind_text(st, 1, k.c_str(), static_cast<int>(k.size()), SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    if (sqlite3_step(st) != SQLITE_DONE) {
      sqlite3_finalize(st);
      db.Fail("write meta of");
    }
  }
  sqlite3_finalize(st);
}

constexpr const char* kSeriesTableSql = "CREATE TABLE IF NOT EXISTS series (idx INTEGER PRIMARY KEY, data BLOB NOT NULL)";

void InsertSeries(Database& db, sqlite3_stmt* st, std::int64_t idx, std::string_view blob) {
  sqlite3_reset(st);
  if (sqlite3_bind_int64(st, 1, idx) != SQLITE_OK ||
      sqlite3_bind_blob(st, 2, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT) != SQLITE_OK) {
    db.Fail("bind a value in");
  }
  if (sqlite3_step(st) != SQLITE_DONE) db.Fail("insert a series into");
}

}  // namespace

Database::Database(const std::filesystem::path& path, bool create) : path_(path) {
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string reason = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw IoError(path.string(), "open", reason);
  }
  sqlite3_busy_timeout(db_, 5000);
}

Database::~Database() { sqlite3_close(db_); }

void Database::Fail(const std::string& operation) const {
  throw IoError(path_.string(), operation, db_ != nullptr ? sqlite3_errmsg(db_) : "no database");
}

void Database::Exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string reason = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw IoError(path_.string(), "write", reason);
  }
}

std::map<std::string, std::string> Database::ReadMeta() {
  std::map<std::string, std::string> meta;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT key, value FROM meta", -1, &st, nullptr) != SQLITE_OK) {
    Fail("read the campaign meta table of");
  }
  while (sqlite3_step(st) == SQLITE_ROW) {
    meta[reinterpret_cast<const char*>(sqlite3_column_text(st, 0))] =
        reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
  }
  sqlite3_finalize(st);
  return meta;
}

std::vector<nlohmann::json> Database::ReadRows(std::size_t columns) {
  std::vector<nlohmann::json> rows;
  sqlite3_stmt* st = Prepare(*this, "SELECT * FROM samples ORDER BY idx");
  if (static_cast<std::size_t>(sqlite3_column_count(st)) != columns) {
    sqlite3_finalize(st);
    Fail("read the samples (columns differ) of");
  }
  int rc = SQLITE_OK;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    nlohmann::json row = nlohmann::json::array();
    for (int i = 0; i < static_cast<int>(columns); ++i) {
      switch (sqlite3_column_type(st, i)) {
        case SQLITE_INTEGER: row.push_back(static_cast<std::int64_t>(sqlite3_column_int64(st, i))); break;
        case SQLITE_FLOAT: row.push_back(sqlite3_column_double(st, i)); break;
        case SQLITE_TEXT:
          row.push_back(std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, i)),
                                    static_cast<std::size_t>(sqlite3_column_bytes(st, i))));
          break;
        default: row.push_back(nullptr); break;
      }
    }
    rows.push_back(std::move(row));
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) Fail("read the samples of");
  return rows;
}

SeriesRows Database::ReadSeries() {
  SeriesRows out;
  sqlite3_stmt* st = Prepare(*this, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'series'");
  const bool present = sqlite3_step(st) == SQLITE_ROW && sqlite3_column_int(st, 0) == 1;
  sqlite3_finalize(st);
  if (!present) return out;
  st = Prepare(*this, "SELECT idx, data FROM series ORDER BY idx");
  int rc = SQLITE_OK;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    const auto* data = static_cast<const char*>(sqlite3_column_blob(st, 1));
    const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(st, 1));
    out.emplace_back(sqlite3_column_int64(st, 0), data == nullptr ? std::string() : std::string(data, bytes));
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) Fail("read the series of");
  return out;
}

std::string SamplesTableSql(const std::vector<std::string>& columns) {
  std::string sql = "CREATE TABLE IF NOT EXISTS samples (";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& c = columns[i];
    sql += (i == 0 ? "" : ", ") + Quote(c) +
           (c == "idx" ? " INTEGER PRIMARY KEY" : IsIntegerColumn(c) ? " INTEGER" : IsTextColumn(c) ? " TEXT" : " REAL");
  }
  return sql + ")";
}

Store::Store(const std::filesystem::path& path, const std::vector<std::string>& columns,
             const std::map<std::string, std::string>& meta, bool series)
    : db_(path, true), columns_(columns), last_commit_(std::chrono::steady_clock::now()) {
  db_.Exec("PRAGMA journal_mode=WAL");
  db_.Exec("PRAGMA synchronous=NORMAL");
  sqlite3_stmt* st = Prepare(db_, "SELECT count(*) FROM sqlite_master WHERE name = 'meta'");
  const bool fresh = sqlite3_step(st) == SQLITE_ROW && sqlite3_column_int(st, 0) == 0;
  sqlite3_finalize(st);
  if (fresh) {
    db_.Exec("BEGIN");
    WriteMeta(db_, meta);
    db_.Exec(SamplesTableSql(columns));
    if (series) db_.Exec(kSeriesTableSql);
    db_.Exec("COMMIT");
  }
}

Store::~Store() {
  try {
    Flush();
  } catch (...) {  // the destructor of a failed run: the rows committed so far stay
  }
  sqlite3_finalize(insert_);
  sqlite3_finalize(insert_series_);
}

std::vector<std::int64_t> Store::Indices() {
  std::vector<std::int64_t> out;
  sqlite3_stmt* st = Prepare(db_, "SELECT idx FROM samples ORDER BY idx");
  while (sqlite3_step(st) == SQLITE_ROW) out.push_back(sqlite3_column_int64(st, 0));
  sqlite3_finalize(st);
  return out;
}

void Store::Insert(const nlohmann::json& row, std::string_view series) {
  if (insert_ == nullptr) insert_ = Prepare(db_, InsertSql("samples", columns_.size()));
  if (!series.empty() && insert_series_ == nullptr) insert_series_ = Prepare(db_, InsertSql("series", 2));
  if (pending_ == 0) db_.Exec("BEGIN");
  InsertRow(db_, insert_, row);
  if (!series.empty()) InsertSeries(db_, insert_series_, row[0].get<std::int64_t>(), series);
  ++pending_;
  const auto now = std::chrono::steady_clock::now();
  if (pending_ >= 64 || now - last_commit_ >= std::chrono::seconds(1)) Flush();
}

void Store::Flush() {
  if (pending_ == 0) return;
  db_.Exec("COMMIT");
  pending_ = 0;
  last_commit_ = std::chrono::steady_clock::now();
}

void WriteResultDatabase(const std::filesystem::path& path, const std::vector<std::string>& columns,
                         const std::map<std::string, std::string>& meta, const std::vector<nlohmann::json>& rows,
                         const SeriesRows* series) {
  Database db(path, true);
  db.Exec("PRAGMA journal_mode=OFF");
  db.Exec("PRAGMA page_size=4096");
  db.Exec("BEGIN");
  WriteMeta(db, meta);
  db.Exec(SamplesTableSql(columns));
  sqlite3_stmt* st = Prepare(db, InsertSql("samples", columns.size()));
  try {
    for (const nlohmann::json& row : rows) InsertRow(db, st, row);
  } catch (...) {
    sqlite3_finalize(st);
    throw;
  }
  sqlite3_finalize(st);
  if (series != nullptr) {
    db.Exec(kSeriesTableSql);
    st = Prepare(db, InsertSql("series", 2));
    try {
      for (const auto& [idx, blob] : *series) InsertSeries(db, st, idx, blob);
    } catch (...) {
      sqlite3_finalize(st);
      throw;
    }
    sqlite3_finalize(st);
  }
  db.Exec("COMMIT");
}

std::string ResultsCsv(const std::vector<std::string>& columns, const std::vector<nlohmann::json>& rows) {
  const auto cell = [](const std::string& s) {
    return s.find_first_of(",\"\n\r") == std::string::npos ? s : Quote(s);
  };
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i != 0) out += ',';
    out += cell(columns[i]);
  }
  out += "\n";
  for (const nlohmann::json& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i != 0) out += ",";
      const nlohmann::json& v = row[i];
      if (v.is_null()) continue;
      if (v.is_number_integer()) {
        out += std::to_string(v.get<std::int64_t>());
      } else if (v.is_number()) {
        out += fmt::format("{}", v.get<double>());
      } else {
        out += cell(v.is_string() ? v.get<std::string>() : v.dump());
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace uuvsmc::campaign
