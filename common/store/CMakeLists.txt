# SQLite recording of the grindid topics: schema, batched writer, read queries. No DDS here,
# so the report and the tests can read a database without the middleware.
add_library(grindid_store
  src/database.cpp
  src/schema.cpp
  src/record_writer.cpp
  src/queries.cpp
  src/utc_clock.cpp)
target_include_directories(grindid_store PUBLIC include)
target_link_libraries(grindid_store PUBLIC SQLite::SQLite3)
