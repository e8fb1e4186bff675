// Whether each acquisition source is still sending, judged on this process's steady clock from
// when its samples and SourceStatusV3_ messages arrive. A source that died (SIGKILL, power cut)
// sends no FINISHED; this is how its readers notice it and tell a cut-off stream from a finished
// one. Chosen over DDS deadline/liveliness QoS because those are requested/offered: a reader
// asking for them matches only writers offering as much, so every writer (ours and foreign tools)
// would have to change, and a source that is alive but has no data would still look alive.
// Not thread-safe: one owner thread feeds and checks it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grindid::dds {

enum class SourceLiveness {
  kRunning,   // samples arriving
  kSilent,    // no sample for silent_after (an idle live source still sends its status)
  kLost,      // nothing at all, not even a status, for lost_after, and no FINISHED
  kFinished,  // its FINISHED status arrived
};
// "running", "silent", "lost", "finished" (the words the logs and the database use).
const char* to_string(SourceLiveness liveness);

struct SourceWatchdogSettings {
  // Below 1 s so that, checked every ~100 ms, a source that stopped is noticed within 1 s of
  // its last sample. At 512 Hz this is hundreds of sample periods: no false alarm from jitter.
  std::chrono::milliseconds silent_after{800};
  // More than twice the source's 1 s status period, so an idle live source (status only) is
  // never taken for lost.
  std::chrono::milliseconds lost_after{2500};
};

struct SourceLivenessChange {
  std::string source_id;
  SourceLiveness from = SourceLiveness::kRunning;
  SourceLiveness to = SourceLiveness::kRunning;
  // Since its last sample (or since it was first heard of, before any sample).
  std::chrono::milliseconds quiet_for{0};
  std::uint64_t samples_published = 0;  // as its last status said
};

// One line for the logs, e.g. "source sim-7 lost: no sample for 2.5 s, no status either and no
// FINISHED (1200 published): its stream is cut off".
std::string describe(const SourceLivenessChange& change);
// Whether the change deserves a warning (silent, lost) rather than an info line (running again).
bool is_alarm(const SourceLivenessChange& change);

class SourceWatchdog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SourceWatchdog(SourceWatchdogSettings settings = {});

  void on_sample(const std::string& source_id, Clock::time_point now);
  // A RUNNING status after FINISHED (the source restarted under its id) makes it running again.
  void on_status(const std::string& source_id, bool finished, std::uint64_t samples_published,
                 Clock::time_point now);

  // The changes between running, silent and lost since the last call, each reported once, in
  // source order. Changes to and from finished are not reported: the status itself says so.
  std::vector<SourceLivenessChange> check(Clock::time_point now);

  std::optional<SourceLiveness> state(const std::string& source_id) const;
  // Since the source last sent anything (sample or status); nullopt for an unknown source.
  std::optional<Clock::duration> quiet_for(const std::string& source_id,
                                           Clock::time_point now) const;
  const SourceWatchdogSettings& settings() const { return settings_; }

 private:
  struct Source {
    Clock::time_point last_sample;  // first heard of, until a sample comes
    Clock::time_point last_heard;   // sample or status
    SourceLiveness reported = SourceLiveness::kRunning;
    bool finished = false;
    std::uint64_t samples_published = 0;
  };
  Source& source(const std::string& source_id, Clock::time_point now);
  SourceLiveness judge(const Source& source, Clock::time_point now) const;

  SourceWatchdogSettings settings_;
  std::map<std::string, Source> sources_;
};

}  // namespace grindid::dds
