#include "grindid/netft/rdt_codec.hpp"

namespace grindid::netft {
namespace {

void put_u16(std::uint8_t* out, std::uint16_t value) {
  out[0] = static_cast<std::uint8_t>(value >> 8);
  out[1] = static_cast<std::uint8_t>(value);
}

void put_u32(std::uint8_t* out, std::uint32_t value) {
  out[0] = static_cast<std::uint8_t>(value >> 24);
  out[1] = static_cast<std::uint8_t>(value >> 16);
  out[2] = static_cast<std::uint8_t>(value >> 8);
  out[3] = static_cast<std::uint8_t>(value);
}

std::uint16_t get_u16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>((in[0] << 8) | in[1]);
}

std::uint32_t get_u32(const std::uint8_t* in) {
  return (std::uint32_t{in[0]} << 24) | (std::uint32_t{in[1]} << 16) | (std::uint32_t{in[2]} << 8) |
         std::uint32_t{in[3]};
}

// Two's complement by value, not by reinterpretation, so it is defined for every bit pattern.
std::int32_t get_i32(const std::uint8_t* in) {
  const std::uint32_t u = get_u32(in);
  return u <= 0x7fffffffu ? static_cast<std::int32_t>(u) : -static_cast<std::int32_t>(~u) - 1;
}

void fail(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
}

}  // namespace

std::array<std::uint8_t, kRequestSize> encode_request(RdtCommand command,
                                                      std::uint32_t sample_count) {
  std::array<std::uint8_t, kRequestSize> out{};
  put_u16(out.data(), kRdtHeader);
  put_u16(out.data() + 2, static_cast<std::uint16_t>(command));
  put_u32(out.data() + 4, sample_count);
  return out;
}

std::optional<RdtRequest> decode_request(const std::uint8_t* data, std::size_t size,
                                         std::string* why) {
  if (size != kRequestSize) {
    fail(why, "request of " + std::to_string(size) + " bytes (expected " +
                  std::to_string(kRequestSize) + ")");
    return std::nullopt;
  }
  if (get_u16(data) != kRdtHeader) {
    fail(why, "request header " + std::to_string(get_u16(data)) + " (expected 0x1234)");
    return std::nullopt;
  }
  RdtRequest request;
  request.command = get_u16(data + 2);
  request.sample_count = get_u32(data + 4);
  return request;
}

std::array<std::uint8_t, kRecordSize> encode_record(const RdtRecord& record) {
  std::array<std::uint8_t, kRecordSize> out{};
  put_u32(out.data(), record.rdt_sequence);
  put_u32(out.data() + 4, record.ft_sequence);
  put_u32(out.data() + 8, record.status);
  for (std::size_t i = 0; i < record.counts.size(); ++i) {
    put_u32(out.data() + 12 + 4 * i, static_cast<std::uint32_t>(record.counts[i]));
  }
  return out;
}

std::optional<RdtRecord> decode_record(const std::uint8_t* data, std::size_t size,
                                       std::string* why) {
  if (size != kRecordSize) {
    fail(why, "datagram of " + std::to_string(size) + " bytes (an RDT record has " +
                  std::to_string(kRecordSize) + ")");
    return std::nullopt;
  }
  RdtRecord record;
  record.rdt_sequence = get_u32(data);
  record.ft_sequence = get_u32(data + 4);
  record.status = get_u32(data + 8);
  for (std::size_t i = 0; i < record.counts.size(); ++i) {
    record.counts[i] = get_i32(data + 12 + 4 * i);
  }
  return record;
}

Wrench to_wrench(const RdtRecord& record, double counts_per_force, double counts_per_torque) {
  Wrench w;
  for (std::size_t i = 0; i < 3; ++i) {
    w.force[i] = static_cast<double>(record.counts[i]) / counts_per_force;
    w.torque[i] = static_cast<double>(record.counts[3 + i]) / counts_per_torque;
  }
  return w;
}

}  // namespace grindid::netft
