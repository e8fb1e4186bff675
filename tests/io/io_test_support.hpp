// Temporary files for the CSV tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "support/scratch_dir.hpp"

namespace grindid::io::test {

class TempFile {
 public:
  explicit TempFile(const std::string& stem, const std::string& contents = "")
      : dir_(stem), path_(dir_.file(stem + ".csv")) {
    std::ofstream(path_) << contents;
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  grindid::test::ScratchDir dir_;
  std::string path_;
};

}  // namespace grindid::io::test
