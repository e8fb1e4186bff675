// The --db text to a store: SQLite by default, PostgreSQL by URI or libpq key=value string, and a
// clear error for anything else (no server needed: libpq only parses here).
#include "grindid/store/store_uri.hpp"

#include <gtest/gtest.h>

#include "grindid/store/database.hpp"

namespace grindid::store {
namespace {

using Kind = StoreUri::Kind;

std::string error_of(const std::string& text) {
  try {
    parse_store_uri(text);
  } catch (const StoreError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(StoreUri, ABareFileAndSqliteColonFileAreSqliteFiles) {
  for (const auto& [text, path] : {std::pair<std::string, std::string>{"run.db", "run.db"},
                                   {"/var/lib/grindid/cell 3.db", "/var/lib/grindid/cell 3.db"},
                                   {"sqlite:run.db", "run.db"},
                                   {"sqlite:/data/x=1.db", "/data/x=1.db"},
                                   {"results/a=b.db", "results/a=b.db"}}) {
    SCOPED_TRACE(text);
    const auto uri = parse_store_uri(text);
    EXPECT_EQ(uri.kind, Kind::kSqlite);
    EXPECT_EQ(uri.target, path);
    EXPECT_EQ(uri.display, path);
  }
}

TEST(StoreUri, PostgresqlAndPostgresUrisAreServersShownWithoutOptions) {
  const auto uri = parse_store_uri("postgresql://grindid@db.plant:5433/recordings?sslmode=require");
  EXPECT_EQ(uri.kind, Kind::kPostgres);
  EXPECT_EQ(uri.target, "postgresql://grindid@db.plant:5433/recordings?sslmode=require");
  EXPECT_EQ(uri.display, "postgresql://grindid@db.plant:5433/recordings");
  const auto short_form = parse_store_uri("postgres://db.plant/recordings");
  EXPECT_EQ(short_form.kind, Kind::kPostgres);
  EXPECT_EQ(short_form.display, "postgresql://db.plant/recordings");
  // Everything left out comes from PG* variables and libpq's defaults.
  EXPECT_EQ(parse_store_uri("postgresql://").kind, Kind::kPostgres);
}

TEST(StoreUri, ALibpqKeyValueStringIsAServer) {
  const auto uri = parse_store_uri("host=db.plant port=5433 dbname=recordings user=grindid");
  EXPECT_EQ(uri.kind, Kind::kPostgres);
  EXPECT_EQ(uri.target, "host=db.plant port=5433 dbname=recordings user=grindid");
  EXPECT_EQ(uri.display, "postgresql://grindid@db.plant:5433/recordings");
  EXPECT_EQ(parse_store_uri(" dbname = recordings").kind, Kind::kPostgres);
}

TEST(StoreUri, BadTextsGiveAClearError) {
  EXPECT_NE(error_of("").find("no database given"), std::string::npos);
  EXPECT_NE(error_of("sqlite:").find("no file name"), std::string::npos);
  EXPECT_NE(error_of("mysql://db/x").find("unknown database scheme"), std::string::npos);
  EXPECT_NE(error_of("postgresql://db/x?no_such_option=1").find("not a valid PostgreSQL"),
            std::string::npos);
  EXPECT_NE(error_of("host=db.plant dbname='unterminated").find("not a valid PostgreSQL"),
            std::string::npos);
}

TEST(StoreUri, APasswordIsRefusedAndNeverRepeated) {
  for (const char* text :
       {"postgresql://grindid:s3cret@db/recordings", "host=db dbname=recordings password=s3cret",
        "postgresql://db/recordings?password=s3cret"}) {
    SCOPED_TRACE(text);
    const auto message = error_of(text);
    EXPECT_NE(message.find("password"), std::string::npos) << message;
    EXPECT_NE(message.find(".pgpass"), std::string::npos) << message;
    EXPECT_EQ(message.find("s3cret"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace grindid::store
