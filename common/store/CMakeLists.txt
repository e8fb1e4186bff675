# Recording of the grindid topics: schema, batched writer, read queries, over SQLite (a file, the
# default) or PostgreSQL (a plant-wide server, libpq). No DDS here, so the report and the tests can
# read a database without the middleware.
add_library(grindid_store
  src/database.cpp
  src/schema.cpp
  src/record_writer.cpp
  src/queries.cpp
  src/utc_clock.cpp
  src/store_uri.cpp
  src/store_writer.cpp
  src/store_reader.cpp
  src/sqlite_writer.cpp
  src/sqlite_reader.cpp
  src/pg_connection.cpp
  src/pg_schema.cpp
  src/pg_writer.cpp
  src/pg_reader.cpp)
target_include_directories(grindid_store PUBLIC include)
target_link_libraries(grindid_store PUBLIC SQLite::SQLite3 PRIVATE PostgreSQL::PostgreSQL)
