// A database path in a fresh temporary folder, removed with the folder afterwards.
#pragma once

#include <filesystem>
#include <random>
#include <string>

namespace grindid::store::testing {

class TempDb {
 public:
  TempDb() {
    std::random_device entropy;
    dir_ = std::filesystem::temp_directory_path() /
           ("grindid-store-" + std::to_string(entropy()) + std::to_string(entropy()));
    std::filesystem::create_directories(dir_);
  }
  ~TempDb() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  TempDb(const TempDb&) = delete;
  TempDb& operator=(const TempDb&) = delete;

  std::string path() const { return (dir_ / "test.db").string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace grindid::store::testing
