#include "pg_connection.hpp"

#include <libpq-fe.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace grindid::store {
namespace {

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// SQLSTATE classes and codes after which the same statement may succeed later.
bool transient_state(const std::string& state) {
  const std::string state_class = state.substr(0, 2);
  return state_class == "08"     // connection exception
         || state_class == "53"  // insufficient resources: disk full, out of memory
         || state_class == "58"  // system error: I/O
         || state_class == "40"  // serialization failure, deadlock
         || state == "57P01"     // admin shutdown (a restart)
         || state == "57P02"     // crash shutdown
         || state == "57P03"     // cannot connect now (starting up)
         || state == "55P03";    // lock not available
}

}  // namespace

PgParams& PgParams::add(const std::string& value) {
  values_.push_back(value);
  null_.push_back(false);
  return *this;
}

PgParams& PgParams::add(std::int64_t value) {
  return add(std::to_string(value));
}

PgParams& PgParams::add_null() {
  values_.emplace_back();
  null_.push_back(true);
  return *this;
}

std::vector<const char*> PgParams::pointers() const {
  std::vector<const char*> pointers(values_.size());
  for (std::size_t i = 0; i < values_.size(); ++i) {
    pointers[i] = null_[i] ? nullptr : values_[i].c_str();
  }
  return pointers;
}

void PgCopyText::separate() {
  if (row_open_) text_ += '\t';
  row_open_ = true;
}

PgCopyText& PgCopyText::add(const std::string& value) {
  separate();
  for (const char c : value) {
    switch (c) {
      case '\\':
        text_ += "\\\\";
        break;
      case '\t':
        text_ += "\\t";
        break;
      case '\n':
        text_ += "\\n";
        break;
      case '\r':
        text_ += "\\r";
        break;
      default:
        text_ += c;
    }
  }
  return *this;
}

PgCopyText& PgCopyText::add(std::int64_t value) {
  separate();
  text_ += std::to_string(value);
  return *this;
}

PgCopyText& PgCopyText::add(double value) {
  if (!std::isfinite(value)) return add_null();
  separate();
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  text_ += text;
  return *this;
}

PgCopyText& PgCopyText::add(const std::optional<std::uint64_t>& value) {
  return value ? add(*value) : add_null();
}

PgCopyText& PgCopyText::add_null() {
  separate();
  text_ += "\\N";
  return *this;
}

void PgCopyText::end_row() {
  text_ += '\n';
  row_open_ = false;
}

bool PgRow::is_null(int column) const {
  return PQgetisnull(result_, row_, column) != 0;
}

double PgRow::column_double(int column) const {
  if (is_null(column)) return std::nan("");
  return std::strtod(PQgetvalue(result_, row_, column), nullptr);
}

std::int64_t PgRow::column_int64(int column) const {
  if (is_null(column)) return 0;
  return std::strtoll(PQgetvalue(result_, row_, column), nullptr, 10);
}

std::string PgRow::column_text(int column) const {
  if (is_null(column)) return {};
  return std::string(PQgetvalue(result_, row_, column),
                     static_cast<std::size_t>(PQgetlength(result_, row_, column)));
}

int PgResult::rows() const {
  return PQntuples(result_.get());
}

void PgResult::clear(pg_result* result) {
  PQclear(result);
}

PgConnection::PgConnection(const StoreUri& uri, const char* application_name)
    : target_(uri.target), location_(uri.display), application_name_(application_name) {
  conn_ = connect_or_throw(true);
}

PgConnection::~PgConnection() {
  if (conn_) PQfinish(conn_);
}

pg_conn* PgConnection::connect_or_throw(bool at_start) {
  // The connection string's own values win over these (they come before the expanded dbname).
  // A server that went away (a cable, not a restart) must not stall the recorder for minutes:
  // connecting gives up after 3 s, and a statement whose server stopped answering after 10 s.
  const char* timeout = std::getenv("PGCONNECT_TIMEOUT") ? nullptr : "3";
  const char* keywords[] = {"connect_timeout",
                            "keepalives_idle",
                            "keepalives_interval",
                            "keepalives_count",
                            "tcp_user_timeout",
                            "fallback_application_name",
                            "dbname",
                            nullptr};
  const char* values[] = {timeout,         "5",    "2", "3", "10000", application_name_.c_str(),
                          target_.c_str(), nullptr};
  PGconn* conn = PQconnectdbParams(keywords, values, 1);
  if (conn && PQstatus(conn) == CONNECTION_OK) {
    // Notices ("relation ... already exists, skipping") are no news to a recorder; libpq would
    // print them to stderr.
    PQsetNoticeProcessor(
        conn, [](void*, const char*) {}, nullptr);
    return conn;
  }
  const std::string message = conn ? trimmed(PQerrorMessage(conn)) : "out of memory";
  PQfinish(conn);
  const std::string what = location_ + ": cannot connect to PostgreSQL: " + message;
  if (at_start) throw StoreError(what);
  throw StoreError::transient_failure(what);
}

bool PgConnection::ensure_connected() {
  if (conn_ && PQstatus(conn_) == CONNECTION_OK) return false;
  if (conn_) PQfinish(conn_);
  conn_ = nullptr;
  conn_ = connect_or_throw(false);
  return true;
}

PgResult PgConnection::exec(const std::string& sql, const PgParams& params) {
  ensure_connected();
  const auto pointers = params.pointers();
  // Without parameters, PQexec: it takes several statements at once (the schema's DDL).
  PGresult* raw = pointers.empty()
                      ? PQexec(conn_, sql.c_str())
                      : PQexecParams(conn_, sql.c_str(), static_cast<int>(pointers.size()), nullptr,
                                     pointers.data(), nullptr, nullptr, 0);
  PgResult result(raw);
  const auto status = raw ? PQresultStatus(raw) : PGRES_FATAL_ERROR;
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
  fail(raw, sql);
}

void PgConnection::copy_in(const std::string& copy_sql, const std::string& rows) {
  ensure_connected();
  {
    PgResult start(PQexec(conn_, copy_sql.c_str()));
    const pg_result* raw = start.get();
    if (!raw || PQresultStatus(raw) != PGRES_COPY_IN) fail(raw, copy_sql);
  }
  if (PQputCopyData(conn_, rows.data(), static_cast<int>(rows.size())) != 1 ||
      PQputCopyEnd(conn_, nullptr) != 1) {
    fail(nullptr, copy_sql);
  }
  // The COPY's outcome, then the end of its results.
  bool failed = false;
  std::unique_ptr<PGresult, void (*)(PGresult*)> first(nullptr, &PQclear);
  while (PGresult* raw = PQgetResult(conn_)) {
    if (!failed && PQresultStatus(raw) != PGRES_COMMAND_OK) {
      failed = true;
      first.reset(raw);
      continue;
    }
    PQclear(raw);
  }
  if (failed) fail(first.get(), copy_sql);
}

void PgConnection::fail(const pg_result* raw, const std::string& sql) const {
  const char* state = raw ? PQresultErrorField(raw, PG_DIAG_SQLSTATE) : nullptr;
  const std::string message = trimmed(raw && *PQresultErrorMessage(raw) ? PQresultErrorMessage(raw)
                                                                        : PQerrorMessage(conn_));
  const std::string what = location_ + ": " + message + " (in: " + sql.substr(0, 60) + ")";
  if (PQstatus(conn_) != CONNECTION_OK || (state && transient_state(state))) {
    throw StoreError::transient_failure(what);
  }
  throw StoreError(what);
}

void PgConnection::rollback_quietly() {
  if (conn_ && PQstatus(conn_) == CONNECTION_OK && PQtransactionStatus(conn_) != PQTRANS_IDLE) {
    PQclear(PQexec(conn_, "ROLLBACK"));
  }
}

}  // namespace grindid::store
