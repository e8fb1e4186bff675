// A live ATI Net F/T sensor over RDT (grindid/netft/rdt_codec.hpp): sends "start high-speed
// streaming, endless" to the sensor, turns each new, in-order, error-free record into a force
// sample, and sends "stop" when destroyed. Everything else is counted and not published:
// wrong-size datagrams (malformed), sequence gaps (lost), duplicates, late (reordered) ones, a
// non-zero status word (sensor_errors) and a sensor clock that does not advance (time_backwards).
// Silence: after silence_timeout_s without a record the start request is sent again (a sensor
// that rebooted resumes) and the sequence bookkeeping restarts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "grindid/netft/rdt_sequence_tracker.hpp"
#include "live_input.hpp"
#include "socket_util.hpp"

namespace grindid::acquisition {

struct NetftConfig {
  std::string address;  // HOST[:PORT], port default 49152
  double counts_per_force = 1.0e6;
  double counts_per_torque = 1.0e6;
  int normal_axis = 2;          // 0 x, 1 y, 2 z
  double normal_sign = 1.0;     // -1 for "-z": compression reads negative on the sensor
  double force_offset_n = 0.0;  // subtracted (a fixed tare); 0: the force exactly as sent
  enum class Clock { kSensor, kArrival } clock = Clock::kSensor;
  double ft_rate_hz = 7000.0;        // the sensor's internal rate: ft_sequence counts these samples
  double contact_min_force_n = 0.5;  // in_contact = F > this
  int receive_buffer_bytes = 4 << 20;
};

class NetftInput : public LiveInput {
 public:
  // Throws std::runtime_error / std::invalid_argument for a bad address or socket failure.
  // Nothing is sent before start().
  NetftInput(NetftConfig config, InputPolicy policy, LiveClock::time_point start);
  ~NetftInput() override;  // sends the stop command

  const std::string& name() const override { return name_; }
  std::vector<int> descriptors() const override { return {socket_.get()}; }
  void on_readable(int fd, LiveClock::time_point now) override;
  void on_tick(LiveClock::time_point now) override;
  // Sends the start request; the silence timer and the clock count from now.
  void start(LiveClock::time_point now) override;

 private:
  void send_request(bool start);
  void handle_datagram(const std::uint8_t* data, std::size_t size, LiveClock::time_point now);
  void bad_input(const std::string& kind, const std::string& message);
  double sensor_time_s(std::uint32_t ft_sequence, LiveClock::time_point now, bool& advanced);

  NetftConfig config_;
  InputPolicy policy_;
  std::string name_;
  UniqueFd socket_;
  LiveClock::time_point start_;
  SilenceWatch silence_;
  netft::RdtSequenceTracker tracker_;
  LiveClock::time_point last_request_;
  bool started_ = false;
  // Sensor clock: time = offset + (ft_sequence - ft_base) / ft_rate_hz, rebased after a
  // silence so that time keeps increasing across a sensor restart.
  std::optional<std::uint32_t> ft_base_;
  std::uint32_t last_ft_ = 0;
  std::uint64_t ticks_ = 0;
  double ft_offset_s_ = 0.0;
  double last_time_s_ = -1.0;
};

}  // namespace grindid::acquisition
