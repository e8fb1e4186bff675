// A live feed of contact CSV lines (header first, then one row per sample, the replay's column
// mapping) from standard input ("-"), a TCP client connecting to tcp://HOST:PORT (one at a
// time; each connection starts with its header), or datagrams to udp://HOST:PORT (each holds
// one or more whole lines). Lines go through io::ContactLineDecoder, the one parser of the
// format, so a live feed gives the same records as the same lines in a file.
#pragma once

#include <memory>
#include <string>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_line_decoder.hpp"
#include "live_input.hpp"
#include "socket_util.hpp"

namespace grindid::acquisition {

struct StreamConfig {
  std::string endpoint;  // "-", tcp://HOST:PORT or udp://HOST:PORT
  int stdin_fd = 0;      // what "-" reads: standard input (a test gives its pipe)
};

class StreamInput : public LiveInput {
 public:
  // Throws std::invalid_argument for a bad endpoint, std::runtime_error when it cannot listen.
  StreamInput(StreamConfig config, const config::InputMapping& mapping, InputPolicy policy,
              LiveClock::time_point start);

  const std::string& name() const override { return name_; }
  std::vector<int> descriptors() const override;
  void on_readable(int fd, LiveClock::time_point now) override;
  void on_tick(LiveClock::time_point now) override;
  void start(LiveClock::time_point now) override { silence_.data(now); }
  // The TCP/UDP port actually bound (for port 0), 0 for stdin.
  std::uint16_t port() const { return port_; }

 private:
  enum class Kind { kStdin, kTcp, kUdp };

  void accept_peer();
  void read_stream(int fd, LiveClock::time_point now);
  void read_datagrams(LiveClock::time_point now);
  void feed(const char* data, std::size_t size, LiveClock::time_point now);
  void line(std::string_view text, LiveClock::time_point now);
  void drain(LiveClock::time_point now);
  void finish_decoder(LiveClock::time_point now);
  void peer_gone(const std::string& why, LiveClock::time_point now);
  void new_decoder();

  StreamConfig config_;
  config::InputMapping mapping_;
  InputPolicy policy_;
  Kind kind_ = Kind::kStdin;
  std::string name_;
  UniqueFd listener_;  // TCP
  UniqueFd socket_;    // TCP peer, UDP socket
  std::uint16_t port_ = 0;
  std::unique_ptr<io::ContactLineDecoder> decoder_;
  std::size_t skipped_before_ = 0;  // decoder rows_skipped() already counted
  std::string pending_;             // a line still waiting for its newline
  SilenceWatch silence_;
  bool has_data_source_ = false;  // stdin, a UDP socket, or a connected TCP peer
};

}  // namespace grindid::acquisition
