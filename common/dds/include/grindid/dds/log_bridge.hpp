// Routes Fast DDS's own log (errors explaining a failed create_*, warnings) into spdlog, so every
// line of a service has the same format and destination.
#pragma once

namespace grindid::dds {

class FastDdsLogBridge {
 public:
  // Replaces Fast DDS's stdout consumer; shows its warnings and errors.
  FastDdsLogBridge();
  // Flushes pending entries and restores the default consumer before spdlog goes away.
  ~FastDdsLogBridge();
  FastDdsLogBridge(const FastDdsLogBridge&) = delete;
  FastDdsLogBridge& operator=(const FastDdsLogBridge&) = delete;
};

}  // namespace grindid::dds
