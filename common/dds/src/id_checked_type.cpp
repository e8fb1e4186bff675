#include "grindid/dds/id_checked_type.hpp"

#include <atomic>
#include <mutex>
#include <string>

#include "grindid/app/rate_limited_log.hpp"

namespace grindid::dds {
namespace {

std::atomic<std::uint64_t> refused{0};

std::uint32_t read_u32(const unsigned char* at, bool little_endian) {
  if (little_endian) {
    return std::uint32_t{at[0]} | std::uint32_t{at[1]} << 8 | std::uint32_t{at[2]} << 16 |
           std::uint32_t{at[3]} << 24;
  }
  return std::uint32_t{at[3]} | std::uint32_t{at[2]} << 8 | std::uint32_t{at[1]} << 16 |
         std::uint32_t{at[0]} << 24;
}

}  // namespace

bool leading_ids_fit(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, std::size_t ids,
                     std::size_t max_length) {
  // 4 bytes of encapsulation (0x0000 big endian, 0x0001 little endian CDR); the body's alignment
  // counts from its start.
  constexpr std::size_t kHeader = 4;
  const std::size_t length = payload.length;
  if (length < kHeader || payload.data == nullptr) return false;
  const bool little_endian = (payload.data[1] & 1) != 0;
  std::size_t body = 0;
  for (std::size_t i = 0; i < ids; ++i) {
    body = (body + 3) & ~std::size_t{3};
    if (kHeader + body + 4 > length) return false;
    const std::uint32_t bytes = read_u32(payload.data + kHeader + body, little_endian);
    body += 4;
    // The length counts the terminating NUL.
    if (bytes > max_length + 1 || bytes > length - kHeader - body) return false;
    body += bytes;
  }
  return true;
}

std::uint64_t refused_for_long_ids() {
  return refused.load();
}

void count_refused_for_long_ids(const char* type_name) {
  static std::mutex mutex;
  static app::RateLimitedLog log(std::chrono::seconds(10), 1);
  const auto total = ++refused;
  std::lock_guard<std::mutex> lock(mutex);
  log.log(spdlog::level::err, "long id",
          std::string("refused a ") + type_name + " whose id is longer than the " +
              std::to_string(kMaxIdLength) + " characters of the IDL (" + std::to_string(total) +
              " refused so far): its writer does not follow idl/grindid.idl");
}

}  // namespace grindid::dds
