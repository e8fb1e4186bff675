// The owner names (origin_filter.hpp) of the stream the last rows came from. Rows arrive in
// batches of one stream, so the names are built when the stream changes, not for every row:
// building them per row (a few string concatenations and allocations each) was a large part of
// the logger's DDS thread at hundreds of thousands of rows a second.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace grindid::logger {

// A source's stream: its samples, truth and status.
class SourceNames {
 public:
  // True when (source_id, epoch) differs from the previous call's (or there was none): the
  // names were rebuilt.
  bool update(std::string_view source_id, std::uint64_t epoch);

  const std::string& source_id() const { return source_id_; }
  std::uint64_t epoch() const { return epoch_; }
  const std::string& owner() const { return owner_; }  // source_owner(source_id, epoch)

 private:
  bool set_ = false;
  std::string source_id_;
  std::uint64_t epoch_ = 0;
  std::string owner_;
};

// One estimator's answers to a source's stream.
class EstimateNames {
 public:
  // True when the ids differ from the previous call's (or there was none): the names were
  // rebuilt.
  bool update(std::string_view estimator_id, std::string_view source_id, std::uint64_t epoch);

  const std::string& estimator_id() const { return estimator_id_; }
  const std::string& owner() const { return owner_; }  // estimator_owner(estimator_id)
  // The seqs' own sequence: "<estimator_id> of <source_owner(source_id, epoch)>".
  const std::string& stream() const { return stream_; }

 private:
  bool set_ = false;
  std::string estimator_id_;
  SourceNames source_;
  std::string owner_;
  std::string stream_;
};

}  // namespace grindid::logger
