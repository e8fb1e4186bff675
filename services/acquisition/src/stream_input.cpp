#include "stream_input.hpp"

#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <stdexcept>

#include "grindid/io/csv_error.hpp"

namespace grindid::acquisition {
namespace {

// A line longer than this without a newline is not CSV from a DAQ: dropped as malformed.
constexpr std::size_t kMaxLineBytes = 64 * 1024;

}  // namespace

StreamInput::StreamInput(StreamConfig config, const config::InputMapping& mapping,
                         InputPolicy policy, LiveClock::time_point start)
    : config_(std::move(config)),
      mapping_(mapping),
      policy_(policy),
      silence_(policy.silence_timeout_s, start) {
  const std::string& e = config_.endpoint;
  if (e == "-") {
    kind_ = Kind::kStdin;
    name_ = "stream stdin";
    set_non_blocking(config_.stdin_fd);
    has_data_source_ = true;
  } else if (e.rfind("tcp://", 0) == 0) {
    kind_ = Kind::kTcp;
    listener_ = listen_tcp(parse_listen_address(e.substr(6)));
    set_non_blocking(listener_.get());
    port_ = bound_port(listener_.get());
  } else if (e.rfind("udp://", 0) == 0) {
    kind_ = Kind::kUdp;
    socket_ = bind_udp(parse_listen_address(e.substr(6)), 4 << 20);
    set_non_blocking(socket_.get());
    port_ = bound_port(socket_.get());
    has_data_source_ = true;
  } else {
    throw std::invalid_argument("stream endpoint '" + e +
                                "': expected '-' (stdin), tcp://HOST:PORT or udp://HOST:PORT");
  }
  if (kind_ != Kind::kStdin) {
    name_ = "stream " + e.substr(0, 6) + parse_listen_address(e.substr(6)).host + ":" +
            std::to_string(port_);
  }
  new_decoder();
  spdlog::info("{}: {}", name_,
               kind_ == Kind::kTcp ? "listening for a CSV line feed" : "reading CSV lines");
}

void StreamInput::new_decoder() {
  decoder_ = std::make_unique<io::ContactLineDecoder>(
      mapping_, name_,
      [this](const std::string& reason) { log_.warn("malformed", "skipped " + reason); });
  skipped_before_ = 0;
  pending_.clear();
}

std::vector<int> StreamInput::descriptors() const {
  switch (kind_) {
    case Kind::kStdin:
      return {config_.stdin_fd};
    case Kind::kUdp:
      return {socket_.get()};
    case Kind::kTcp:
      if (socket_.valid()) return {listener_.get(), socket_.get()};
      return {listener_.get()};
  }
  return {};
}

void StreamInput::on_readable(int fd, LiveClock::time_point now) {
  if (ended()) return;
  if (kind_ == Kind::kTcp && fd == listener_.get()) {
    accept_peer();
  } else if (kind_ == Kind::kUdp) {
    read_datagrams(now);
  } else {
    read_stream(fd, now);
  }
}

void StreamInput::accept_peer() {
  UniqueFd peer(::accept4(listener_.get(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK));
  if (!peer.valid()) return;  // the client gave up meanwhile
  if (socket_.valid()) {
    log_.warn("second-peer", name_ + ": refused a second connection (one feed at a time)");
    return;  // peer closes
  }
  socket_ = std::move(peer);
  has_data_source_ = true;
  silence_.data(LiveClock::now());
  new_decoder();  // each connection starts with its header
  spdlog::info("{}: peer connected", name_);
}

void StreamInput::read_stream(int fd, LiveClock::time_point now) {
  std::array<char, 64 * 1024> buffer;
  const ssize_t n = ::read(fd, buffer.data(), buffer.size());
  if (n > 0) {
    feed(buffer.data(), static_cast<std::size_t>(n), now);
    return;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return;
  const std::string why = n == 0 ? "end of stream" : system_error_text(errno);
  if (kind_ == Kind::kStdin) {
    if (!pending_.empty()) line(pending_, now);
    pending_.clear();
    finish_decoder(now);
    spdlog::info("{}: {} ({} rows, {} skipped)", name_, why, decoder_->rows_read(),
                 decoder_->rows_skipped());
    end();
    return;
  }
  peer_gone(why, now);
}

void StreamInput::peer_gone(const std::string& why, LiveClock::time_point now) {
  // A partial last line is not a row: the peer went away in the middle of it.
  if (!pending_.empty()) {
    ++counters_.malformed;
    log_.warn("malformed", name_ + ": incomplete last line dropped");
    pending_.clear();
  }
  finish_decoder(now);
  socket_.reset();
  has_data_source_ = false;
  ++counters_.disconnects;
  if (policy_.stop_on_disconnect) {
    spdlog::warn("{}: peer disconnected ({}); ending the stream (on_disconnect: stop)", name_, why);
    end();
  } else {
    log_.warn("disconnect", name_ + ": peer disconnected (" + why +
                                "); waiting for the next one (on_disconnect: wait)");
  }
}

void StreamInput::read_datagrams(LiveClock::time_point now) {
  std::array<char, 65536> buffer;
  for (int i = 0; i < 256 && !ended(); ++i) {
    const ssize_t n = ::recv(socket_.get(), buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n < 0) return;
    feed(buffer.data(), static_cast<std::size_t>(n), now);
    // A datagram ends its last line.
    if (!pending_.empty()) {
      line(pending_, now);
      pending_.clear();
    }
  }
}

void StreamInput::feed(const char* data, std::size_t size, LiveClock::time_point now) {
  silence_.data(now);
  std::size_t begin = 0;
  for (std::size_t i = 0; i < size && !ended(); ++i) {
    if (data[i] != '\n') continue;
    if (pending_.empty()) {
      line(std::string_view(data + begin, i - begin), now);
    } else {
      pending_.append(data + begin, i - begin);
      line(pending_, now);
      pending_.clear();
    }
    begin = i + 1;
  }
  if (ended()) return;
  pending_.append(data + begin, size - begin);
  if (pending_.size() > kMaxLineBytes) {
    ++counters_.malformed;
    log_.warn("malformed",
              name_ + ": a line longer than " + std::to_string(kMaxLineBytes) + " bytes dropped");
    pending_.clear();
  }
}

void StreamInput::line(std::string_view text, LiveClock::time_point now) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  ++counters_.received;
  try {
    decoder_->push_line(text);
  } catch (const io::CsvError& error) {
    // A bad header, or a malformed row under input.on_malformed: fail: a clear stop.
    spdlog::error("{}", error.what());
    end(error.what());
    return;
  }
  drain(now);
}

void StreamInput::finish_decoder(LiveClock::time_point now) {
  if (!decoder_->header_seen()) return;  // nothing came: nothing to release
  try {
    decoder_->finish();
  } catch (const io::CsvError& error) {
    spdlog::error("{}", error.what());
    end(error.what());
    return;
  }
  drain(now);
}

void StreamInput::drain(LiveClock::time_point now) {
  const std::size_t skipped = decoder_->rows_skipped();
  if (skipped > skipped_before_) {
    counters_.malformed += skipped - skipped_before_;
    skipped_before_ = skipped;
    if (policy_.stop_on_bad_input) {
      end(name_ + ": malformed row (on_bad_input: stop)");
      return;
    }
  }
  while (auto record = decoder_->pop()) {
    InputRecord out;
    out.time_s = record->time_s;
    out.utc_s = utc_now_s();
    out.arrival = now;
    out.force_n = record->force_n;
    out.penetration_m = record->penetration_m;
    out.velocity_mps = record->velocity_mps;
    out.power_w = record->power_w;
    out.in_contact = record->in_contact;
    push(out);
  }
}

void StreamInput::on_tick(LiveClock::time_point now) {
  if (!has_data_source_ || !silence_.check(now)) return;
  ++counters_.silences;
  const std::string message =
      "no line for " + std::to_string(silence_.silent_for_s(now)) + " s (silence_timeout_s)";
  if (policy_.stop_on_silence) {
    spdlog::error("{}: {}; stopping (on_silence: stop)", name_, message);
    end(name_ + ": " + message + " (on_silence: stop)");
    return;
  }
  log_.warn("silence", name_ + ": " + message);
}

}  // namespace grindid::acquisition
