// The recording schema in PostgreSQL: the SQLite tables (schema.hpp) with the same columns,
// units and unique keys, plus a schema_version table that says which migrations have run.
#pragma once

#include "pg_connection.hpp"

namespace grindid::store {

// The version create_pg_schema brings a database to.
int pg_schema_version();

// Creates the tables of an empty database or runs the migrations an older one lacks, in one
// transaction under an advisory lock (loggers starting together do not race), then checks the
// columns. Throws StoreError for a database of a newer grindid or with foreign tables.
void create_pg_schema(PgConnection& db);

enum class PgSchemaCheck {
  kCurrent,        // a recorder's: create_pg_schema has migrated the database
  kCurrentOrOlder  // a reader's: it does not migrate, and reads an older database as such
};

// Throws StoreError unless every table exists with the expected columns (those of an older
// version accepted when check allows it). Returns the version found: 1 without the advisories,
// 2 without the estimate skips, pg_schema_version() for a current database.
int check_pg_schema(PgConnection& db, PgSchemaCheck check);

}  // namespace grindid::store
