// A fresh, private temporary folder for one test (mkdtemp under $TMPDIR or /tmp), removed with its
// contents when the object goes away. Two runs of the suite at once never share a file name.
#pragma once

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace grindid::test {

// Creates the folder; label only makes it recognisable ("grindid-<label>-XXXXXX"). The caller
// removes it.
inline std::filesystem::path make_scratch_dir(const std::string& label) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("grindid-" + label + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
  }
  return pattern;
}

// The folder as an object that removes it when it goes away.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& label) : path_(make_scratch_dir(label)) {}
  ~ScratchDir() {
    std::error_code ignored;
    if (!keep_) std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // A path inside the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Leaves the folder in place (e.g. so a failed test's logs can be read).
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
};

// One private folder for the whole test process, removed when the process ends.
inline const ScratchDir& process_scratch_dir() {
  static const ScratchDir dir("test");
  return dir;
}

}  // namespace grindid::test
