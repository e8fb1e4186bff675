// A stand-in ATI Net F/T sensor for tests and benchmarks: RDT over UDP on 127.0.0.1, byte for
// byte as the real sensor (grindid/netft/rdt_codec.hpp). It binds an ephemeral port, writes it
// to --port-file, waits for a start request (0x1234, command 2), streams --count records at
// --rate Hz to the requester, writes what it sent to --summary (key=value lines), then waits up
// to --linger s for the stop command (command 0) and exits.
//
// Injections, every --inject-every records (0: none), in turn: a dropped record, a duplicated
// one, two adjacent records swapped, a malformed datagram (wrong size) before a record, and a
// record with a non-zero status word. They are spaced so that no two interact.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>
#include <vector>

#include "fake_netft_pattern.hpp"
#include "grindid/netft/rdt_codec.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace netft = grindid::netft;

struct Tally {
  std::uint64_t records = 0;  // rdt_sequence numbers used (1..records)
  std::uint64_t datagrams = 0;
  std::uint64_t dropped = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t malformed = 0;
  std::uint64_t status_errors = 0;
  std::uint64_t send_errors = 0;  // datagrams the system refused to send
  bool stop_received = false;
  double seconds = 0.0;
};

netft::RdtRecord record_for(std::uint64_t k, std::uint32_t ft_step, bool status_error) {
  netft::RdtRecord r;
  r.rdt_sequence = static_cast<std::uint32_t>(k + 1);
  r.ft_sequence = static_cast<std::uint32_t>(k * ft_step);
  r.status = status_error ? 0x80020000u : 0u;
  r.counts = grindid::test::fake_netft_counts(k);
  return r;
}

std::optional<netft::RdtRequest> wait_request(int fd, sockaddr_in& from, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
  std::uint8_t buffer[64];
  socklen_t length = sizeof from;
  const ssize_t n =
      ::recvfrom(fd, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &length);
  if (n < 0) return std::nullopt;
  return netft::decode_request(buffer, static_cast<std::size_t>(n));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "A stand-in ATI Net F/T sensor (RDT over UDP on 127.0.0.1) for tests and benchmarks."};
  std::string port_file, summary_file;
  double rate_hz = 1000.0;
  std::uint64_t count = 1000;
  std::uint64_t inject_every = 0;
  std::uint32_t ft_step = 7;
  double wait_s = 30.0, linger_s = 5.0;
  cli.add_option("--port-file", port_file, "write the bound UDP port here")->required();
  cli.add_option("--summary", summary_file, "write what was sent here (key=value)")->required();
  cli.add_option("--rate", rate_hz, "records per second")->check(CLI::PositiveNumber);
  cli.add_option("--count", count, "records (rdt_sequence 1..count)");
  cli.add_option("--inject-every", inject_every, "inject one fault every N records (0: none)");
  cli.add_option("--ft-step", ft_step, "ft_sequence increment per record (7000 Hz / rate)");
  cli.add_option("--wait", wait_s, "seconds to wait for the start request");
  cli.add_option("--linger", linger_s, "seconds to wait for the stop request afterwards");
  CLI11_PARSE(cli, argc, argv);

  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in self{};
  self.sin_family = AF_INET;
  self.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  self.sin_port = 0;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&self), sizeof self) != 0) {
    std::perror("fake_netft_sensor: bind");
    return 1;
  }
  socklen_t self_length = sizeof self;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&self), &self_length);
  {
    std::ofstream(port_file + ".tmp") << ntohs(self.sin_port) << "\n";
    std::rename((port_file + ".tmp").c_str(), port_file.c_str());  // appears complete
  }

  sockaddr_in client{};
  const auto request = wait_request(fd, client, static_cast<int>(wait_s * 1000));
  if (!request || request->command != 2) {
    std::cerr << "fake_netft_sensor: no start request within " << wait_s << " s\n";
    return 1;
  }
  if (::connect(fd, reinterpret_cast<sockaddr*>(&client), sizeof client) != 0) {
    std::perror("fake_netft_sensor: connect");
    return 1;
  }

  Tally tally;
  tally.records = count;
  const auto send = [&](const std::uint8_t* data, std::size_t size) {
    // A full socket buffer (ENOBUFS/EAGAIN) is retried: the sensor's own loss is not the test.
    // Anything else (ECONNREFUSED: the client is gone) is counted, and the datagram not sent.
    while (::send(fd, data, size, 0) < 0) {
      if (errno != ENOBUFS && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        ++tally.send_errors;
        return;
      }
      std::this_thread::yield();
    }
    ++tally.datagrams;
  };
  const auto send_record = [&](std::uint64_t k, bool status_error) {
    const auto bytes = netft::encode_record(record_for(k, ft_step, status_error));
    send(bytes.data(), bytes.size());
  };

  const auto started = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const std::uint64_t fifth = inject_every / 5;
  for (std::uint64_t k = 0; k < count; ++k) {
    const auto due =
        started + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(k));
    if (Clock::now() < due) std::this_thread::sleep_until(due);
    // Faults only where the next records are ordinary ones (k + 1 < count for the swap).
    const std::uint64_t phase = inject_every >= 10 && k > 0 && k + 1 < count ? k % inject_every : 1;
    if (inject_every >= 10 && phase == fifth) {
      ++tally.dropped;
      continue;
    }
    if (inject_every >= 10 && phase == 2 * fifth) {
      send_record(k, false);
      send_record(k, false);
      ++tally.duplicated;
      continue;
    }
    if (inject_every >= 10 && phase == 3 * fifth) {
      send_record(k + 1, false);
      send_record(k, false);  // arrives after a later one: reordered
      ++tally.reordered;
      ++k;
      continue;
    }
    if (inject_every >= 10 && phase == 4 * fifth) {
      const std::vector<std::uint8_t> junk((k / inject_every) % 2 ? 35 : 40, 0xab);
      send(junk.data(), junk.size());
      ++tally.malformed;
    }
    const bool status_error = inject_every >= 10 && phase == 0;
    if (status_error) ++tally.status_errors;
    send_record(k, status_error);
  }
  tally.seconds = std::chrono::duration<double>(Clock::now() - started).count();

  const auto write_summary = [&] {
    std::ofstream out(summary_file + ".tmp");
    out << "records=" << tally.records << "\ndatagrams=" << tally.datagrams
        << "\ndropped=" << tally.dropped << "\nduplicated=" << tally.duplicated
        << "\nreordered=" << tally.reordered << "\nmalformed=" << tally.malformed
        << "\nstatus_errors=" << tally.status_errors << "\nsend_errors=" << tally.send_errors
        << "\nseconds=" << tally.seconds << "\nstop_received=" << (tally.stop_received ? 1 : 0)
        << "\n";
    out.close();
    std::rename((summary_file + ".tmp").c_str(), summary_file.c_str());
  };
  write_summary();
  const auto linger_until = Clock::now() + std::chrono::duration<double>(linger_s);
  while (!tally.stop_received && Clock::now() < linger_until) {
    sockaddr_in from{};
    const auto again = wait_request(fd, from, 50);
    if (again && again->command == 0) tally.stop_received = true;
  }
  write_summary();
  ::close(fd);
  return 0;
}
