// The recording schema (design contract): tables runs, samples, estimates, status, truth,
// source_status, advisories and estimate_skips (the last three added later: an older file gets
// them when a logger opens it).
#pragma once

#include <string>
#include <vector>

#include "grindid/store/database.hpp"

namespace grindid::store {

// Switches the file to WAL and creates the tables that are missing; a samples table of an older
// grindid (without utc_s) gets that column. Tables that exist must
// have exactly the expected columns, otherwise StoreError names the table.
void create_schema(Database& db);

// Throws StoreError unless every table exists with the expected columns.
void check_schema(Database& db);

// Whether `table` has `column` (a database of an older grindid may lack a later column).
bool table_has_column(Database& db, const std::string& table, const std::string& column);

// Column names of each table, in schema order (used by check_schema and the tests).
const std::vector<std::pair<std::string, std::vector<std::string>>>& schema_columns();

}  // namespace grindid::store
