#include "grindid/checkpoint/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "grindid/checkpoint/percent_encoding.hpp"

namespace grindid::checkpoint {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw CheckpointError("checkpoint " + path + ": " + what);
}

[[noreturn]] void fail_errno(const std::string& path, const std::string& what) {
  fail(path, what + ": " + std::strerror(errno));
}

// Closes the descriptor however the write ends.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno(path, "write");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string checkpoint_path(const std::string& folder, const std::string& estimator_id) {
  std::string name = percent_encode(estimator_id);
  // '/' would leave the folder, a leading '.' would hide the file or name "..".
  std::string safe;
  for (const char c : name) {
    if (c == '/') {
      safe += "%2F";
    } else if (c == '.' && safe.empty()) {
      safe += "%2E";
    } else {
      safe += c;
    }
  }
  return (std::filesystem::path(folder) / (safe + ".checkpoint")).string();
}

void write_checkpoint_file(const std::string& path, const Checkpoint& checkpoint) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) fail(path, "cannot create the folder " + folder.string() + ": " + error.message());

  std::string temporary = path + ".XXXXXX";
  Descriptor fd(::mkstemp(temporary.data()));  // mode 0600
  if (fd.get() < 0) fail_errno(path, "cannot create a temporary file next to it");
  try {
    write_all(fd.get(), format_checkpoint(checkpoint), temporary);
    if (::fsync(fd.get()) != 0) fail_errno(temporary, "fsync");
    if (::close(fd.release()) != 0) fail_errno(temporary, "close");
    if (std::rename(temporary.c_str(), path.c_str()) != 0) fail_errno(path, "rename");
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
  // The rename itself is durable only once the folder is.
  Descriptor directory(::open(folder.c_str(), O_RDONLY | O_DIRECTORY));
  if (directory.get() >= 0) ::fsync(directory.get());
}

std::optional<Checkpoint> read_checkpoint_file(const std::string& path) {
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    if (errno == ENOENT) return std::nullopt;
    fail_errno(path, "cannot open");
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno(path, "read");
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxFileBytes) {
      fail(path, "larger than " + std::to_string(kMaxFileBytes) + " bytes, not a checkpoint");
    }
  }
  try {
    return parse_checkpoint(text);
  } catch (const CheckpointError& error) {
    fail(path, error.what());
  }
}

}  // namespace grindid::checkpoint
