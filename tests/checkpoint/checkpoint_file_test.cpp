// Checkpoint files: the atomic replacement, one file per estimator id, and a clear error naming
// the file for one that is damaged.
#include "grindid/checkpoint/checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sample_checkpoint.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::checkpoint::testing {
namespace {

std::string error_of(const std::string& path) {
  try {
    read_checkpoint_file(path);
  } catch (const CheckpointError& error) {
    return error.what();
  }
  return "";
}

TEST(CheckpointFile, IsWrittenReplacedAndReadBack) {
  const test::ScratchDir dir("checkpoint");
  const std::string folder = dir.file("nested/folder");
  Checkpoint c = sample_checkpoint();
  const std::string path = checkpoint_path(folder, c.estimator_id);
  EXPECT_FALSE(read_checkpoint_file(path).has_value());
  write_checkpoint_file(path, c);
  c.stream.last_seq = 1000;
  write_checkpoint_file(path, c);
  const auto back = read_checkpoint_file(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->stream.last_seq, 1000u);
  EXPECT_EQ(back->estimator_id, c.estimator_id);
  EXPECT_EQ(back->state.entries.size(), c.state.entries.size());
  // Only the checkpoint itself is left: no temporary files.
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    ++files;
    EXPECT_EQ(entry.path().string(), path);
  }
  EXPECT_EQ(files, 1u);
}

TEST(CheckpointFile, TheNameStaysInTheFolder) {
  EXPECT_EQ(checkpoint_path("/d", "ukf-1"), "/d/ukf-1.checkpoint");
  EXPECT_EQ(checkpoint_path("/d", "../x/y"), "/d/%2E.%2Fx%2Fy.checkpoint");
  EXPECT_EQ(checkpoint_path("/d", "a b"), "/d/a%20b.checkpoint");
}

TEST(CheckpointFile, ADamagedFileIsAnErrorNamingIt) {
  const test::ScratchDir dir("checkpoint");
  const std::string path = dir.file("ukf.checkpoint");
  const std::string text = format_checkpoint(sample_checkpoint());
  std::ofstream(path, std::ios::binary) << text.substr(0, text.size() / 2);
  const std::string error = error_of(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;

  std::ofstream(path, std::ios::binary | std::ios::trunc) << "";
  EXPECT_NE(error_of(path).find(path), std::string::npos);
}

TEST(CheckpointFile, AFolderInsteadOfAFileIsAnError) {
  const test::ScratchDir dir("checkpoint");
  std::filesystem::create_directory(dir.file("ukf.checkpoint"));
  EXPECT_NE(error_of(dir.file("ukf.checkpoint")).find(dir.file("ukf.checkpoint")),
            std::string::npos);
}

TEST(CheckpointFile, AnUnwritableFolderIsAnErrorNamingTheFile) {
  const test::ScratchDir dir("checkpoint");
  std::ofstream(dir.file("not-a-folder")) << "x";
  const std::string path = dir.file("not-a-folder/ukf.checkpoint");
  try {
    write_checkpoint_file(path, sample_checkpoint());
    ADD_FAILURE() << "wrote into a file as if it were a folder";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace grindid::checkpoint::testing
