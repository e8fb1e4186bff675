#include "replay_source.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace grindid::acquisition {

ReplaySource::ReplaySource(const std::string& path, const config::InputMapping& mapping)
    : path_(path), reader_(path, mapping, [](const std::string& reason) {
        spdlog::warn("skipped {}", reason);
      }) {}

std::optional<SourceSample> ReplaySource::next() {
  const auto record = reader_.next();
  if (!record) return std::nullopt;
  SourceSample out;
  out.time_s = record->time_s;
  out.penetration_m = record->penetration_m;
  out.velocity_mps = record->velocity_mps;
  out.force_n = record->force_n;
  out.power_w = record->power_w;
  out.in_contact = record->in_contact;
  return out;
}

std::string ReplaySource::default_source_id() const {
  return "replay-" + std::filesystem::path(path_).stem().string();
}

void ReplaySource::report_end() const {
  // Each skipped row was logged as it was met; this is the tally.
  spdlog::info("{}: {} rows published, {} skipped{}", path_, reader_.rows_read(),
               reader_.rows_skipped(),
               reader_.velocity_differentiated() ? " (velocity differentiated from x)" : "");
}

}  // namespace grindid::acquisition
