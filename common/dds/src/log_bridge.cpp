#include "grindid/dds/log_bridge.hpp"

#include <spdlog/spdlog.h>

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <memory>
#include <string>

#include "grindid/app/rate_limited_log.hpp"

namespace grindid::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

// Fast DDS repeats some warnings for every change (a reader at its resource limits: "Maximum
// number of allowed reserved payloads reached", "Problem copying CacheChange", thousands a second
// while a reader is behind and its writer resends): each kind of message, its category and first
// words, is logged a few times per 10 s and the next line says how many were left out.
constexpr std::size_t kKindPrefix = 32;

class SpdlogConsumer : public fdds::LogConsumer {
 public:
  // Fast DDS calls it from its one logging thread.
  void Consume(const fdds::Log::Entry& entry) override {
    const char* category = entry.context.category ? entry.context.category : "fastdds";
    const auto level = entry.kind == fdds::Log::Kind::Error     ? spdlog::level::err
                       : entry.kind == fdds::Log::Kind::Warning ? spdlog::level::warn
                                                                : spdlog::level::debug;
    const std::string kind = std::string(category) + ": " + entry.message.substr(0, kKindPrefix);
    repeats_.log(level, kind, "[fastdds " + std::string(category) + "] " + entry.message);
  }

 private:
  app::RateLimitedLog repeats_{std::chrono::seconds(10), 3};
};

}  // namespace

FastDdsLogBridge::FastDdsLogBridge() {
  fdds::Log::ClearConsumers();
  fdds::Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
  fdds::Log::SetVerbosity(fdds::Log::Kind::Warning);
}

FastDdsLogBridge::~FastDdsLogBridge() {
  fdds::Log::Flush();
  fdds::Log::ClearConsumers();
  fdds::Log::RegisterConsumer(std::make_unique<fdds::StdoutErrConsumer>());
}

}  // namespace grindid::dds
