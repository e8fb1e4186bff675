// The StoreReader implementations open_store_reader chooses from.
#pragma once

#include <memory>
#include <string>

#include "grindid/store/store_reader.hpp"
#include "grindid/store/store_uri.hpp"

namespace grindid::store {

std::unique_ptr<StoreReader> open_sqlite_file_reader(const std::string& path);
std::unique_ptr<StoreReader> open_pg_reader(const StoreUri& uri);

}  // namespace grindid::store
