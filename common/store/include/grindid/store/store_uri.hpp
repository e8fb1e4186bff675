// Where a recording lives, as named on a command line or in logger.db: an SQLite file
// ("FILE", "sqlite:FILE") or a PostgreSQL database (a "postgresql://" or "postgres://" URI, or a
// libpq "key=value ..." string; the PG* environment variables fill what it leaves out).
#pragma once

#include <string>

namespace grindid::store {

struct StoreUri {
  enum class Kind { kSqlite, kPostgres };
  Kind kind = Kind::kSqlite;
  // The SQLite file path, or the libpq connection string as given.
  std::string target;
  // What logs and errors show: the file path, or "postgresql://user@host:port/dbname" with only
  // the parts the text gave.
  std::string display;
};

// Throws StoreError naming the problem: an empty text or file name, an unknown scheme
// ("mysql://..."), a connection string libpq cannot parse, or one with a password (a password
// belongs in ~/.pgpass or PGPASSFILE, never on a command line or in a config a log repeats).
StoreUri parse_store_uri(const std::string& text);

// The --db help text of the programs that read or write a recording.
inline constexpr const char* kStoreHelp =
    "recording: an SQLite file (FILE or sqlite:FILE) or a PostgreSQL database "
    "(postgresql://user@host:port/dbname or a libpq key=value string; passwords in ~/.pgpass)";

}  // namespace grindid::store
