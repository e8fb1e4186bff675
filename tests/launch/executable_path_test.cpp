#include "executable_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace grindid::launch {
namespace {

TEST(ResolveExecutable, FindsNamesInTheBinDirThenInPath) {
  const auto from_path = resolve_executable("sh", "/nonexistent");
  EXPECT_EQ(from_path.substr(from_path.size() - 3), "/sh");
  EXPECT_EQ(access(from_path.c_str(), X_OK), 0);
  EXPECT_EQ(resolve_executable("sh", "/bin"), "/bin/sh");
  EXPECT_EQ(resolve_executable("/bin/sh", "/nonexistent"), "/bin/sh");
  EXPECT_THROW(resolve_executable("grindid-no-such-program", "/bin"), std::runtime_error);
  EXPECT_THROW(resolve_executable("/nonexistent/sh", "/bin"), std::runtime_error);
  EXPECT_FALSE(own_bin_dir().empty());
}

}  // namespace
}  // namespace grindid::launch
