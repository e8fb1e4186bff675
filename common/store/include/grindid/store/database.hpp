// Thin RAII layer over the sqlite3 C API: a connection and its prepared statements.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace grindid::store {

// Every store failure, with the database's location and the store's own message.
class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& what, int sqlite_code = 0)
      : std::runtime_error(what), sqlite_code_(sqlite_code) {}
  // A failure of a store other than SQLite (a lost server connection) that may pass.
  static StoreError transient_failure(const std::string& what) {
    StoreError error(what);
    error.transient_ = true;
    return error;
  }

  // SQLite's extended result code (e.g. SQLITE_FULL, SQLITE_IOERR_WRITE); 0 when the error
  // did not come from SQLite.
  int sqlite_code() const { return sqlite_code_; }
  // A full disk, an I/O error, a locked or busy file, no memory, a server restarting or out of
  // reach: the same write may succeed later, so a recorder keeps its rows and retries instead of
  // giving up.
  bool transient() const;

 private:
  int sqlite_code_ = 0;
  bool transient_ = false;
};

class Statement;

// Deletes a database file with its -wal and -shm companions (missing files are fine).
// Throws StoreError when a file exists but cannot be removed.
void remove_database_files(const std::string& path);

class Database {
 public:
  enum class Mode {
    kReadWriteCreate,  // the recorder: creates the file if needed
    kReadOnly,         // reports and tests: never changes the file
  };

  Database(const std::string& path, Mode mode);
  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  // Whether a transaction is open (SQLite may have rolled one back by itself after an error).
  bool in_transaction() const;
  // Rows changed by the last INSERT/UPDATE; 0 after an ignored INSERT OR IGNORE.
  int changes() const;
  std::int64_t last_insert_rowid() const;
  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }

  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

// A prepared statement: bind (1-based), step, read columns (0-based), reset, repeat.
class Statement {
 public:
  Statement(const Database& db, const std::string& sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // NaN and infinities are bound as NULL: SQLite has no NaN, and NULL says "no value".
  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, const std::string& value);
  // Binds without a copy (SQLITE_STATIC): value must stay alive and unchanged until the
  // statement is reset. For the writer's hot inserts, whose rows outlive their step.
  Statement& bind_unowned(int index, const std::string& value);
  Statement& bind_null(int index);
  // Index of a named parameter (":name"), 0 if the SQL has none of that name.
  int parameter_index(const char* name) const;

  // True while a row is available; false when done. Throws on error.
  bool step();
  void reset();  // ready to bind and step again (clears bindings)

  bool is_null(int column) const;
  double column_double(int column) const;  // NULL reads as NaN
  std::int64_t column_int64(int column) const;
  std::string column_text(int column) const;

 private:
  const Database* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace grindid::store
