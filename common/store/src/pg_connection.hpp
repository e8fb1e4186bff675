// Thin RAII layer over libpq: one connection that reconnects on demand, results, and the
// parameter lists of the statements (text format: libpq converts nothing behind our back).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grindid/store/database.hpp"
#include "grindid/store/store_uri.hpp"

struct pg_conn;
struct pg_result;

namespace grindid::store {

// The values of one statement's $1, $2, ...
class PgParams {
 public:
  PgParams& add(const std::string& value);
  PgParams& add(std::int64_t value);
  PgParams& add(std::uint64_t value) { return add(static_cast<std::int64_t>(value)); }
  PgParams& add_null();
  std::size_t size() const { return values_.size(); }
  // Pointers into this object, valid while it is unchanged.
  std::vector<const char*> pointers() const;

 private:
  std::vector<std::string> values_;
  std::vector<bool> null_;
};

// Rows in COPY's text format: fields separated by tabs, \N for NULL, one line per row.
// NaN doubles and empty optionals are NULL (as in SQLite: NULL says "no value").
class PgCopyText {
 public:
  PgCopyText& add(const std::string& value);
  PgCopyText& add(std::int64_t value);
  PgCopyText& add(std::uint64_t value) { return add(static_cast<std::int64_t>(value)); }
  PgCopyText& add(double value);
  PgCopyText& add(const std::optional<std::uint64_t>& value);
  PgCopyText& add_null();
  void end_row();
  const std::string& text() const { return text_; }

 private:
  void separate();

  std::string text_;
  bool row_open_ = false;
};

// One row of a result, read like an SQLite Statement (see row_mapping.hpp).
class PgRow {
 public:
  PgRow(const pg_result* result, int row) : result_(result), row_(row) {}
  bool is_null(int column) const;
  double column_double(int column) const;  // NULL reads as NaN
  std::int64_t column_int64(int column) const;
  std::string column_text(int column) const;

 private:
  const pg_result* result_;
  int row_;
};

class PgResult {
 public:
  explicit PgResult(pg_result* result) : result_(result, &clear) {}
  int rows() const;
  PgRow row(int index) const { return PgRow(result_.get(), index); }
  const pg_result* get() const { return result_.get(); }

 private:
  static void clear(pg_result* result);
  std::unique_ptr<pg_result, void (*)(pg_result*)> result_;
};

class PgConnection {
 public:
  // Connects now: a wrong URI, refused credentials or a server out of reach throw StoreError
  // naming uri.display (never the password, which a StoreUri does not hold).
  PgConnection(const StoreUri& uri, const char* application_name);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // Reconnects when the connection was lost; returns true if it did. A server still out of
  // reach throws a transient StoreError.
  bool ensure_connected();
  // Runs one statement; an error throws StoreError, transient() for a lost connection, a server
  // shutting down or starting, too little disk or memory, or a deadlock.
  PgResult exec(const std::string& sql, const PgParams& params = {});
  // Runs "COPY ... FROM STDIN" with rows in COPY's text format (PgCopyText); errors as exec().
  void copy_in(const std::string& copy_sql, const std::string& rows);
  // Rolls back an open transaction, if the connection still stands (errors are ignored).
  void rollback_quietly();
  const std::string& location() const { return location_; }

 private:
  pg_conn* connect_or_throw(bool at_start);
  // Throws the StoreError of a failed statement (result may be nullptr).
  [[noreturn]] void fail(const pg_result* result, const std::string& sql) const;

  std::string target_;
  std::string location_;
  std::string application_name_;
  pg_conn* conn_ = nullptr;
};

}  // namespace grindid::store
