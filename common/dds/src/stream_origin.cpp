#include "grindid/dds/stream_origin.hpp"

#include <algorithm>
#include <cstdio>

namespace grindid::dds {

ParticipantId participant_of(const WriterId& writer) {
  ParticipantId participant{};
  std::copy_n(writer.begin(), participant.size(), participant.begin());
  return participant;
}

std::string to_string(const ParticipantId& participant) {
  std::string text;
  char byte[4];
  for (const auto value : participant) {
    std::snprintf(byte, sizeof byte, "%02x", static_cast<unsigned>(value));
    if (!text.empty()) text += '.';
    text += byte;
  }
  return text;
}

bool plausible_seq(std::optional<std::uint64_t> last, std::uint64_t seq) {
  if (seq > kMaxSeq) return false;
  return !last || seq <= *last || seq - *last <= kMaxSeqJump;
}

Origin StreamOrigins::on_sample(const std::string& stream, const WriterId& writer,
                                const StillMatched& still_matched) {
  // find before emplace: emplace builds its node (a copy of the key) even when the key is there,
  // and this runs for every sample.
  auto it = owners_.find(stream);
  if (it == owners_.end()) {
    owners_.emplace(stream, writer);
    return Origin::kOwner;
  }
  if (it->second == writer) return Origin::kOwner;
  // Another writer of the owner's own participant (it recreated its writer) is the owner too.
  if (participant_of(it->second) == participant_of(writer)) {
    it->second = writer;
    return Origin::kOwner;
  }
  if (still_matched && still_matched(it->second)) {
    ++foreign_;
    return Origin::kForeign;
  }
  it->second = writer;
  return Origin::kTakeover;
}

std::optional<ParticipantId> StreamOrigins::owner(const std::string& stream) const {
  const auto found = owners_.find(stream);
  if (found == owners_.end()) return std::nullopt;
  return participant_of(found->second);
}

bool StreamOrigins::owner_alive(const std::string& stream,
                                const StillMatched& still_matched) const {
  const auto found = owners_.find(stream);
  return found != owners_.end() && still_matched && still_matched(found->second);
}

bool StreamOrigins::may_speak_for(const std::string& stream,
                                  const ParticipantId& participant) const {
  const auto found = owner(stream);
  return !found || *found == participant;
}

}  // namespace grindid::dds
