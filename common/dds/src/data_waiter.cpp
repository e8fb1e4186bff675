#include "grindid/dds/data_waiter.hpp"

#include <fastdds/dds/core/condition/StatusCondition.hpp>

#include "grindid/dds/checked.hpp"

namespace grindid::dds {

DataWaiter::DataWaiter() {
  wait_set_.attach_condition(guard_);
}

DataWaiter::~DataWaiter() {
  fdds::ConditionSeq attached;
  wait_set_.get_conditions(attached);
  for (auto* condition : attached) wait_set_.detach_condition(*condition);
}

void DataWaiter::watch(fdds::DataReader* reader) {
  auto& condition = reader->get_statuscondition();
  condition.set_enabled_statuses(fdds::StatusMask::data_available());
  wait_set_.attach_condition(condition);
}

bool DataWaiter::wait(std::chrono::milliseconds timeout) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  fdds::ConditionSeq active;
  const auto code = wait_set_.wait(
      active, eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                             static_cast<std::uint32_t>(ns % 1000000000)));
  if (guard_.get_trigger_value()) guard_.set_trigger_value(false);
  return code == ReturnCode::RETCODE_OK;
}

void DataWaiter::wake() {
  guard_.set_trigger_value(true);
}

}  // namespace grindid::dds
