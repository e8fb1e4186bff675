#include "netft_input.hpp"

#include <spdlog/spdlog.h>
#include <sys/socket.h>

#include <array>
#include <cerrno>

#include "grindid/netft/rdt_codec.hpp"

namespace grindid::acquisition {
namespace {

// Datagrams read per readiness event before the other inputs get their turn.
constexpr int kMaxDatagramsPerRead = 256;

double seconds_since(LiveClock::time_point start, LiveClock::time_point now) {
  return std::chrono::duration<double>(now - start).count();
}

}  // namespace

NetftInput::NetftInput(NetftConfig config, InputPolicy policy, LiveClock::time_point start)
    : config_(std::move(config)),
      policy_(policy),
      start_(start),
      silence_(policy.silence_timeout_s, start) {
  const auto where = parse_host_port(config_.address, netft::kDefaultPort);
  name_ = "netft " + where.text();
  socket_ = connect_udp(where, config_.receive_buffer_bytes);
  spdlog::info("{}: RDT over UDP ({} counts/N, {} counts/N*m, normal {}{}, {} clock)", name_,
               config_.counts_per_force, config_.counts_per_torque,
               config_.normal_sign < 0 ? "-" : "", "xyz"[config_.normal_axis],
               config_.clock == NetftConfig::Clock::kSensor ? "sensor" : "arrival");
}

NetftInput::~NetftInput() {
  if (started_) send_request(false);
}

void NetftInput::start(LiveClock::time_point now) {
  start_ = now;
  silence_.data(now);
  send_request(true);
  last_request_ = now;
  started_ = true;
  spdlog::info("{}: start streaming requested", name_);
}

void NetftInput::send_request(bool start) {
  const auto request = netft::encode_request(
      start ? netft::RdtCommand::kStartHighSpeedStreaming : netft::RdtCommand::kStopStreaming, 0);
  if (::send(socket_.get(), request.data(), request.size(), MSG_DONTWAIT) < 0) {
    log_.warn("send", name_ + ": sending the " + (start ? "start" : "stop") +
                          " request failed: " + system_error_text(errno));
  }
}

void NetftInput::on_readable(int /*fd*/, LiveClock::time_point /*now*/) {
  std::array<std::uint8_t, 2048> buffer{};
  for (int i = 0; i < kMaxDatagramsPerRead && !ended(); ++i) {
    // MSG_TRUNC: the datagram's real length even when it is longer than the buffer.
    const ssize_t n = ::recv(socket_.get(), buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      // ECONNREFUSED: nothing listens at the sensor's port (yet); the silence timer re-requests.
      log_.warn("receive", name_ + ": receive failed: " + system_error_text(errno));
      return;
    }
    handle_datagram(buffer.data(), static_cast<std::size_t>(n), LiveClock::now());
  }
}

void NetftInput::bad_input(const std::string& kind, const std::string& message) {
  log_.warn(kind, name_ + ": " + message + (policy_.stop_on_bad_input ? "; stopping" : ""));
  if (policy_.stop_on_bad_input) end(name_ + ": " + message + " (on_bad_input: stop)");
}

double NetftInput::sensor_time_s(std::uint32_t ft_sequence, LiveClock::time_point now,
                                 bool& advanced) {
  advanced = true;
  if (!ft_base_) {
    // First record, or the first after a silence: continue from the arrival time, never behind
    // what was already published.
    const double arrival = seconds_since(start_, now);
    ft_offset_s_ =
        last_time_s_ < 0.0 ? 0.0 : std::max(arrival, last_time_s_ + 1.0 / config_.ft_rate_hz);
    ft_base_ = ft_sequence;
    last_ft_ = ft_sequence;
    return ft_offset_s_;
  }
  const auto step = static_cast<std::int32_t>(ft_sequence - last_ft_);
  if (step <= 0) {
    advanced = false;
    return last_time_s_;
  }
  last_ft_ = ft_sequence;
  // Ticks since the base as a 64-bit count: exact, no accumulated rounding.
  ticks_ += static_cast<std::uint64_t>(step);
  return ft_offset_s_ + static_cast<double>(ticks_) / config_.ft_rate_hz;
}

void NetftInput::handle_datagram(const std::uint8_t* data, std::size_t size,
                                 LiveClock::time_point now) {
  ++counters_.received;
  silence_.data(now);
  std::string why;
  const auto record = netft::decode_record(data, size, &why);
  if (!record) {
    ++counters_.malformed;
    bad_input("malformed", why);
    return;
  }
  const auto verdict = tracker_.classify(record->rdt_sequence);
  counters_.lost = tracker_.counts().lost;
  switch (verdict) {
    case netft::SequenceVerdict::kDuplicate:
      ++counters_.duplicated;
      bad_input("duplicate", "duplicate rdt_sequence " + std::to_string(record->rdt_sequence));
      return;
    case netft::SequenceVerdict::kLate:
    case netft::SequenceVerdict::kTooOld:
      ++counters_.reordered;
      bad_input("reordered", "rdt_sequence " + std::to_string(record->rdt_sequence) +
                                 " arrived after a later one (dropped: the output stays in order)");
      return;
    case netft::SequenceVerdict::kNext:
      break;
  }
  if (tracker_.last_gap() > 0) {
    bad_input("lost", std::to_string(tracker_.last_gap()) +
                          " datagram(s) lost before rdt_sequence " +
                          std::to_string(record->rdt_sequence));
    if (ended()) return;
  }
  if (record->status != 0) {
    ++counters_.sensor_errors;
    char status[16];
    std::snprintf(status, sizeof status, "0x%08x", record->status);
    bad_input("status", "rdt_sequence " + std::to_string(record->rdt_sequence) + ": status word " +
                            status + " (sensor error; not data)");
    return;
  }
  bool advanced = true;
  const double time_s = config_.clock == NetftConfig::Clock::kSensor
                            ? sensor_time_s(record->ft_sequence, now, advanced)
                            : seconds_since(start_, now);
  if (!advanced || time_s <= last_time_s_) {
    ++counters_.time_backwards;
    bad_input("time", "rdt_sequence " + std::to_string(record->rdt_sequence) + ": ft_sequence " +
                          std::to_string(record->ft_sequence) + " does not advance the clock");
    return;
  }
  last_time_s_ = time_s;

  InputRecord out;
  out.time_s = time_s;
  out.utc_s = utc_now_s();  // RDT carries no absolute time: the arrival's
  out.arrival = now;
  const auto wrench =
      netft::to_wrench(*record, config_.counts_per_force, config_.counts_per_torque);
  const double raw = wrench.force[static_cast<std::size_t>(config_.normal_axis)];
  out.force_n = config_.normal_sign < 0 ? -raw : raw;
  if (config_.force_offset_n != 0.0) out.force_n -= config_.force_offset_n;
  out.in_contact = out.force_n > config_.contact_min_force_n;
  push(out);
}

void NetftInput::on_tick(LiveClock::time_point now) {
  if (!started_) return;
  const bool began = silence_.check(now);
  if (!silence_.silent()) return;
  if (began) {
    ++counters_.silences;
    const std::string message =
        "no record for " + std::to_string(silence_.silent_for_s(now)) + " s (silence_timeout_s)";
    if (policy_.stop_on_silence) {
      spdlog::error("{}: {}; stopping (on_silence: stop)", name_, message);
      end(name_ + ": " + message + " (on_silence: stop)");
      return;
    }
    log_.warn("silence", name_ + ": " + message + "; requesting the stream again");
    // A restarted sensor numbers from scratch: start the bookkeeping afresh.
    tracker_.reset();
    ft_base_.reset();
    ticks_ = 0;
  }
  if (now - last_request_ >= std::chrono::duration<double>(policy_.silence_timeout_s)) {
    send_request(true);
    last_request_ = now;
  }
}

}  // namespace grindid::acquisition
