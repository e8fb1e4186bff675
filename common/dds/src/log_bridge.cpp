#include "grindid/dds/log_bridge.hpp"

#include <spdlog/spdlog.h>

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <memory>

namespace grindid::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

class SpdlogConsumer : public fdds::LogConsumer {
 public:
  void Consume(const fdds::Log::Entry& entry) override {
    const char* category = entry.context.category ? entry.context.category : "fastdds";
    switch (entry.kind) {
      case fdds::Log::Kind::Error:
        spdlog::error("[fastdds {}] {}", category, entry.message);
        break;
      case fdds::Log::Kind::Warning:
        spdlog::warn("[fastdds {}] {}", category, entry.message);
        break;
      case fdds::Log::Kind::Info:
        spdlog::debug("[fastdds {}] {}", category, entry.message);
        break;
    }
  }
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
