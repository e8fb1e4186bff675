#include "monitor_config.hpp"

#include "grindid/config/duration.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::monitor {
MonitorConfig load_monitor_config(const std::string& path) {
  MonitorConfig c;
  if (path.empty()) return c;
  const auto doc = config::YamlDocument::load(path);
  if (!doc.root() || doc.root().IsNull()) return c;
  const config::MappingReader root(doc, doc.root(), "");
  c.dds = dds::parse_dds_settings_of(root, doc.file());
  if (const auto m = root.optional_child("monitor")) {
    c.refresh_hz = m->optional<double>("refresh_hz", c.refresh_hz);
    if (!(c.refresh_hz > 0.0 && c.refresh_hz <= 50.0)) m->fail("refresh_hz", "must be in (0, 50]");
    c.model.stale_after = config::optional_duration(*m, "stale_after_s", c.model.stale_after);
    c.model.rate_window = config::optional_duration(*m, "rate_window_s", c.model.rate_window);
    c.estimate_depth = m->optional<int>("estimate_depth", c.estimate_depth);
    if (c.estimate_depth < 1) m->fail("estimate_depth", "must be >= 1");
    c.discovery_wait_s = m->optional<double>("discovery_wait_s", c.discovery_wait_s);
    if (!(c.discovery_wait_s > 0.0)) m->fail("discovery_wait_s", "must be > 0 (seconds)");
    auto& advisories = c.model.advisories;
    advisories.active_for =
        config::optional_duration(*m, "advisories_active_s", advisories.active_for);
    const int per_source =
        m->optional<int>("advisories_per_source", static_cast<int>(advisories.max_per_source));
    if (per_source < 1) m->fail("advisories_per_source", "must be >= 1");
    advisories.max_per_source = static_cast<std::size_t>(per_source);
  }
  root.reject_unknown_keys();
  return c;
}

}  // namespace grindid::monitor
