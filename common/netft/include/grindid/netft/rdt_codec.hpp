// ATI Net F/T raw data transfer (RDT) over UDP, byte for byte (all fields big-endian):
//   request (client -> sensor port 49152), 8 bytes: uint16 header 0x1234, uint16 command,
//     uint32 sample count (0 = endless). Commands: 0 stop streaming, 2 start high-speed streaming.
//   record (sensor -> client), 36 bytes: uint32 rdt_sequence, uint32 ft_sequence, uint32 status,
//     int32 Fx, Fy, Fz, Tx, Ty, Tz in counts (divide by counts per force / per torque).
// rdt_sequence counts the datagrams the sensor sent, ft_sequence its internal samples; a status
// other than 0 means the sensor flags the reading (saturation, fault) and it is not data.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace grindid::netft {

inline constexpr std::uint16_t kRdtHeader = 0x1234;
inline constexpr std::uint16_t kDefaultPort = 49152;
inline constexpr std::size_t kRequestSize = 8;
inline constexpr std::size_t kRecordSize = 36;
inline constexpr double kDefaultCountsPerUnit = 1.0e6;

enum class RdtCommand : std::uint16_t { kStopStreaming = 0, kStartHighSpeedStreaming = 2 };

struct RdtRequest {
  std::uint16_t command = 0;
  std::uint32_t sample_count = 0;  // 0: endless
};

struct RdtRecord {
  std::uint32_t rdt_sequence = 0;
  std::uint32_t ft_sequence = 0;
  std::uint32_t status = 0;
  std::array<std::int32_t, 6> counts{};  // Fx Fy Fz Tx Ty Tz
};

std::array<std::uint8_t, kRequestSize> encode_request(RdtCommand command,
                                                      std::uint32_t sample_count = 0);
// nullopt (with the reason in why, when given) for a wrong size or header. The command value is
// not checked: the caller decides which commands it knows.
std::optional<RdtRequest> decode_request(const std::uint8_t* data, std::size_t size,
                                         std::string* why = nullptr);

std::array<std::uint8_t, kRecordSize> encode_record(const RdtRecord& record);
// nullopt (with the reason in why) unless size is exactly kRecordSize: a truncated or padded
// datagram is never read as a record.
std::optional<RdtRecord> decode_record(const std::uint8_t* data, std::size_t size,
                                       std::string* why = nullptr);

// Counts to SI: forces in N, torques in N*m.
struct Wrench {
  std::array<double, 3> force{};
  std::array<double, 3> torque{};
};
Wrench to_wrench(const RdtRecord& record, double counts_per_force, double counts_per_torque);

}  // namespace grindid::netft
