#include "socket_util.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace grindid::acquisition {

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

std::string HostPort::text() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

namespace {

HostPort parse_address(const std::string& text, std::uint16_t default_port, bool any_port) {
  HostPort out;
  std::string port_text;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string::npos) throw std::invalid_argument("'" + text + "': missing ']'");
    out.host = text.substr(1, close - 1);
    if (close + 1 < text.size()) {
      if (text[close + 1] != ':') throw std::invalid_argument("'" + text + "': expected ':PORT'");
      port_text = text.substr(close + 2);
    }
  } else {
    const auto colon = text.rfind(':');
    if (colon != std::string::npos && text.find(':') != colon) {
      throw std::invalid_argument("'" + text + "': write an IPv6 address as [ADDRESS]:PORT");
    }
    out.host = text.substr(0, colon);
    if (colon != std::string::npos) port_text = text.substr(colon + 1);
  }
  if (out.host.empty()) throw std::invalid_argument("'" + text + "': no host");
  if (port_text.empty()) {
    if (default_port == 0) throw std::invalid_argument("'" + text + "': no port (HOST:PORT)");
    out.port = default_port;
    return out;
  }
  unsigned long port = 0;
  std::size_t used = 0;
  try {
    port = std::stoul(port_text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const unsigned long lowest = any_port ? 0 : 1;
  if (used != port_text.size() || port < lowest || port > 65535) {
    throw std::invalid_argument("'" + text + "': port '" + port_text + "' is not " +
                                std::to_string(lowest) + "..65535");
  }
  out.port = static_cast<std::uint16_t>(port);
  return out;
}

}  // namespace

HostPort parse_host_port(const std::string& text, std::uint16_t default_port) {
  return parse_address(text, default_port, false);
}

HostPort parse_listen_address(const std::string& text) {
  return parse_address(text, 0, true);
}

std::string system_error_text(int error_number) {
  return std::strerror(error_number);
}

SocketAddress resolve(const HostPort& where, int socktype) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = socktype;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(where.port);
  const int rc = ::getaddrinfo(where.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0 || !found) {
    throw std::runtime_error(where.text() + ": cannot resolve: " + gai_strerror(rc));
  }
  SocketAddress out;
  std::memcpy(&out.storage, found->ai_addr, found->ai_addrlen);
  out.length = static_cast<socklen_t>(found->ai_addrlen);
  out.family = found->ai_family;
  ::freeaddrinfo(found);
  return out;
}

namespace {

UniqueFd open_socket(const HostPort& where, const SocketAddress& address, int type) {
  UniqueFd fd(::socket(address.family, type | SOCK_CLOEXEC, 0));
  if (!fd.valid()) {
    throw std::runtime_error(where.text() + ": socket: " + system_error_text(errno));
  }
  return fd;
}

void set_receive_buffer(int fd, int bytes) {
  // Best effort: the kernel caps it at net.core.rmem_max; a smaller buffer only means less
  // slack while the DDS writer blocks.
  if (bytes > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
}

}  // namespace

UniqueFd connect_udp(const HostPort& where, int receive_buffer_bytes) {
  const auto address = resolve(where, SOCK_DGRAM);
  auto fd = open_socket(where, address, SOCK_DGRAM);
  set_receive_buffer(fd.get(), receive_buffer_bytes);
  if (::connect(fd.get(), reinterpret_cast<const sockaddr*>(&address.storage), address.length) !=
      0) {
    throw std::runtime_error(where.text() + ": connect: " + system_error_text(errno));
  }
  return fd;
}

UniqueFd bind_udp(const HostPort& where, int receive_buffer_bytes) {
  const auto address = resolve(where, SOCK_DGRAM);
  auto fd = open_socket(where, address, SOCK_DGRAM);
  set_receive_buffer(fd.get(), receive_buffer_bytes);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&address.storage), address.length) != 0) {
    throw std::runtime_error(where.text() + ": bind: " + system_error_text(errno));
  }
  return fd;
}

UniqueFd listen_tcp(const HostPort& where) {
  const auto address = resolve(where, SOCK_STREAM);
  auto fd = open_socket(where, address, SOCK_STREAM);
  const int one = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&address.storage), address.length) != 0) {
    throw std::runtime_error(where.text() + ": bind: " + system_error_text(errno));
  }
  if (::listen(fd.get(), 4) != 0) {
    throw std::runtime_error(where.text() + ": listen: " + system_error_text(errno));
  }
  return fd;
}

std::uint16_t bound_port(int fd) {
  sockaddr_storage storage{};
  socklen_t length = sizeof storage;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&storage), &length) != 0) return 0;
  if (storage.ss_family == AF_INET) {
    return ntohs(reinterpret_cast<const sockaddr_in*>(&storage)->sin_port);
  }
  if (storage.ss_family == AF_INET6) {
    return ntohs(reinterpret_cast<const sockaddr_in6*>(&storage)->sin6_port);
  }
  return 0;
}

void set_non_blocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

}  // namespace grindid::acquisition
