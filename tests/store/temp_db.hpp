// A database path in a fresh temporary folder, removed with the folder afterwards.
#pragma once

#include <string>

#include "support/scratch_dir.hpp"

namespace grindid::store::testing {

class TempDb {
 public:
  std::string path() const { return dir_.file("test.db"); }

 private:
  grindid::test::ScratchDir dir_{"store"};
};

}  // namespace grindid::store::testing
