#include "grindid/store/store_reader.hpp"

#include "readers.hpp"

namespace grindid::store {

std::unique_ptr<StoreReader> open_store_reader(const std::string& uri) {
  const StoreUri parsed = parse_store_uri(uri);
  if (parsed.kind == StoreUri::Kind::kPostgres) return open_pg_reader(parsed);
  return open_sqlite_file_reader(parsed.target);
}

}  // namespace grindid::store
