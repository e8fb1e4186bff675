#include "line_prefixer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace grindid::launch {
namespace {

// Collects what a LinePrefixer writes through an in-memory FILE.
class MemoryFile {
 public:
  MemoryFile() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryFile() {
    std::fclose(file_);
    std::free(buffer_);
  }
  std::FILE* get() { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_;
};

TEST(LinePrefixer, PrefixesEveryCompleteLine) {
  MemoryFile out;
  LinePrefixer prefixer("ukf | ", out.get());
  prefixer.feed("one\ntwo\n");
  EXPECT_EQ(out.text(), "ukf | one\nukf | two\n");
}

TEST(LinePrefixer, JoinsLinesSplitAcrossReads) {
  MemoryFile out;
  LinePrefixer prefixer("> ", out.get());
  prefixer.feed("par");
  EXPECT_EQ(out.text(), "");
  prefixer.feed("tial\nne");
  prefixer.feed("xt");
  EXPECT_EQ(out.text(), "> partial\n");
  prefixer.finish();
  EXPECT_EQ(out.text(), "> partial\n> next\n");
  prefixer.finish();  // nothing pending: writes nothing
  EXPECT_EQ(out.text(), "> partial\n> next\n");
}

TEST(LinePrefixer, KeepsEmptyLines) {
  MemoryFile out;
  LinePrefixer prefixer("x | ", out.get());
  prefixer.feed("\n\n");
  EXPECT_EQ(out.text(), "x | \nx | \n");
}

TEST(MakePrefix, PadsToTheWidestName) {
  EXPECT_EQ(make_prefix("rls", 6, false, 0), "rls    | ");
  EXPECT_EQ(make_prefix("logger", 6, false, 0), "logger | ");
  const auto coloured = make_prefix("rls", 3, true, 1);
  EXPECT_NE(coloured.find("\033["), std::string::npos);
  EXPECT_NE(coloured.find("rls"), std::string::npos);
  EXPECT_NE(make_prefix("rls", 3, true, 0), coloured);  // another colour per process
}

}  // namespace
}  // namespace grindid::launch
