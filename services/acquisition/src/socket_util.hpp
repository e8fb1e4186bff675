// Thin RAII and parsing helpers over POSIX sockets for the live inputs (IPv4/IPv6 via
// getaddrinfo). Errors throw std::runtime_error naming the address and the system error.
#pragma once

#include <sys/socket.h>

#include <cstdint>
#include <string>

namespace grindid::acquisition {

// Owns a file descriptor.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd() { reset(); }
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void reset(int fd = -1);

 private:
  int fd_ = -1;
};

struct HostPort {
  std::string host;
  std::uint16_t port = 0;
  std::string text() const;  // host:port ([host]:port for IPv6)
};

// "HOST", "HOST:PORT", "[V6]:PORT"; default_port when no port is given (0: a port is required).
// Throws std::invalid_argument naming what is wrong.
HostPort parse_host_port(const std::string& text, std::uint16_t default_port = 0);
// An address to bind: "HOST:PORT" where PORT 0 lets the system pick a free port (bound_port).
HostPort parse_listen_address(const std::string& text);

// A resolved socket address.
struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
  int family = 0;
};
SocketAddress resolve(const HostPort& where, int socktype);

// A UDP socket connected to where (only its datagrams are received).
UniqueFd connect_udp(const HostPort& where, int receive_buffer_bytes);
// A UDP socket bound to where.
UniqueFd bind_udp(const HostPort& where, int receive_buffer_bytes);
// A listening TCP socket bound to where (SO_REUSEADDR).
UniqueFd listen_tcp(const HostPort& where);
// The port a socket is bound to (for port 0 = ephemeral).
std::uint16_t bound_port(int fd);

void set_non_blocking(int fd);
// errno as text.
std::string system_error_text(int error_number);

}  // namespace grindid::acquisition
