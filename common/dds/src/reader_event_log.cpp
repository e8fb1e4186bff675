#include <spdlog/spdlog.h>

#include <algorithm>

#include "grindid/dds/typed_reader.hpp"

namespace grindid::dds {
namespace {

WriterId writer_of(const eprosima::fastrtps::rtps::GUID_t& guid) {
  WriterId writer{};
  std::copy_n(std::begin(guid.guidPrefix.value), 12, writer.begin());
  std::copy_n(std::begin(guid.entityId.value), 4, writer.begin() + 12);
  return writer;
}

}  // namespace

WriterId writer_of(const fdds::SampleInfo& info) {
  return writer_of(info.sample_identity.writer_guid());
}

bool ReaderEventLog::writer_matched(const WriterId& writer) const {
  std::lock_guard<std::mutex> lock(matched_mutex_);
  return matched_writers_.count(writer) > 0;
}

void ReaderEventLog::on_subscription_matched(fdds::DataReader*,
                                             const fdds::SubscriptionMatchedStatus& status) {
  {
    std::lock_guard<std::mutex> lock(matched_mutex_);
    eprosima::fastrtps::rtps::GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, status.last_publication_handle);
    const WriterId writer = writer_of(guid);
    if (status.current_count_change > 0) matched_writers_.insert(writer);
    if (status.current_count_change < 0) matched_writers_.erase(writer);
  }
  spdlog::debug("{}: {} writer(s) matched ({:+d})", topic_, status.current_count,
                status.current_count_change);
}

void ReaderEventLog::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) {
  lost_.fetch_add(static_cast<std::uint64_t>(status.total_count_change));
  spdlog::warn("{}: {} sample(s) lost ({} in total)", topic_, status.total_count_change,
               status.total_count);
}

void ReaderEventLog::on_sample_rejected(fdds::DataReader*,
                                        const fdds::SampleRejectedStatus& status) {
  // A reliable writer resends rejected samples; frequent rejections mean the reader is too slow
  // for its resource limits.
  rejected_.fetch_add(static_cast<std::uint64_t>(status.total_count_change));
  spdlog::debug("{}: {} sample(s) rejected by resource limits ({} in total)", topic_,
                status.total_count_change, status.total_count);
}

void ReaderEventLog::on_requested_incompatible_qos(
    fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& status) {
  spdlog::warn("{}: a writer offers incompatible QoS (policy id {}), not matched", topic_,
               status.last_policy_id);
}

}  // namespace grindid::dds
