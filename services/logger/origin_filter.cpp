#include "origin_filter.hpp"

#include <spdlog/spdlog.h>

namespace grindid::logger {
namespace {

// The first few refusals one by one, then every 1000th: a hostile publisher at full rate must
// not turn the log into a copy of its stream.
constexpr std::uint64_t kLoggedOneByOne = 5;
constexpr std::uint64_t kLogEvery = 1000;
// Stream names come from the wire: bounded there, cut here too before they reach the log.
constexpr std::size_t kLoggedNameLength = 64;

std::string shortened(const std::string& text) {
  if (text.size() <= kLoggedNameLength) return text;
  return text.substr(0, kLoggedNameLength) + "...(" + std::to_string(text.size()) + " bytes)";
}

}  // namespace

std::string source_owner(const std::string& source_id, std::uint64_t epoch) {
  return "source " + source_id + " epoch " + std::to_string(epoch);
}
std::string estimator_owner(const std::string& estimator_id) {
  return "estimator " + estimator_id;
}

Refusal OriginFilter::admit(const std::string& what, const std::string& owner,
                            const dds::WriterId& writer,
                            const dds::StreamOrigins::StillMatched& matched) {
  // The participant is formatted only for a log line: this runs for every row.
  const auto participant = [&] { return dds::to_string(dds::participant_of(writer)); };
  switch (origins_.on_sample(owner, writer, matched)) {
    case dds::Origin::kForeign:
      warn("foreign writer", what, owner, "participant " + participant() + " does not own it",
           ++foreign_);
      return Refusal::kForeign;
    case dds::Origin::kTakeover:
      spdlog::info("{} now comes from participant {} (the previous one is gone)", shortened(owner),
                   participant());
      break;
    case dds::Origin::kOwner:
      break;
  }
  return Refusal::kNone;
}

Refusal OriginFilter::admit(const std::string& what, const std::string& owner,
                            const std::string& stream, std::uint64_t seq,
                            const dds::WriterId& writer,
                            const dds::StreamOrigins::StillMatched& matched) {
  const auto last = last_seq_.find(stream);
  const auto last_seq =
      last == last_seq_.end() ? std::nullopt : std::optional<std::uint64_t>(last->second);
  if (!dds::plausible_seq(last_seq, seq)) {
    warn("implausible seq", what, stream, "seq " + std::to_string(seq), ++implausible_);
    return Refusal::kImplausibleSeq;
  }
  if (const auto refusal = admit(what, owner, writer, matched); refusal != Refusal::kNone) {
    return refusal;
  }
  if (last == last_seq_.end()) {
    last_seq_.emplace(stream, seq);
  } else if (seq > last->second) {
    last->second = seq;
  }
  return Refusal::kNone;
}

bool OriginFilter::speaks_for(const std::string& what, const std::string& owner,
                              const dds::WriterId& writer) {
  if (origins_.may_speak_for(owner, dds::participant_of(writer))) return true;
  warn("foreign writer", what, owner,
       "participant " + dds::to_string(dds::participant_of(writer)) + " does not own it",
       ++foreign_);
  return false;
}

void OriginFilter::warn(const char* reason, const std::string& what, const std::string& stream,
                        const std::string& detail, std::uint64_t count) {
  if (count > kLoggedOneByOne && count % kLogEvery != 0) return;
  spdlog::warn("{} of {} refused ({}): {}; {} refused so far", what, shortened(stream), reason,
               detail, count);
}

}  // namespace grindid::logger
