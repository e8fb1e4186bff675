#include <spdlog/spdlog.h>

#include "grindid/dds/typed_reader.hpp"

namespace grindid::dds {

void ReaderEventLog::on_subscription_matched(fdds::DataReader*,
                                             const fdds::SubscriptionMatchedStatus& status) {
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
