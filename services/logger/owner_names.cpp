#include "owner_names.hpp"

#include "origin_filter.hpp"

namespace grindid::logger {

bool SourceNames::update(std::string_view source_id, std::uint64_t epoch) {
  if (set_ && epoch == epoch_ && source_id == source_id_) return false;
  set_ = true;
  source_id_.assign(source_id);
  epoch_ = epoch;
  owner_ = source_owner(source_id_, epoch_);
  return true;
}

bool EstimateNames::update(std::string_view estimator_id, std::string_view source_id,
                           std::uint64_t epoch) {
  const bool source_changed = source_.update(source_id, epoch);
  if (set_ && !source_changed && estimator_id == estimator_id_) return false;
  set_ = true;
  estimator_id_.assign(estimator_id);
  owner_ = estimator_owner(estimator_id_);
  stream_ = estimator_id_ + " of " + source_.owner();
  return true;
}

}  // namespace grindid::logger
