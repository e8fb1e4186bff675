// An alarm with hysteresis, shared by the innovation monitors: raised when a statistic goes
// beyond its alarm level, cleared only once it is back within a lower clear level, so that a
// statistic hovering at the threshold does not raise it again and again.
#pragma once

namespace grindid::estimation {

class AlarmLatch {
 public:
  bool on() const { return on_; }

  // Returns true when this call raised the alarm.
  bool update(bool beyond_alarm, bool within_clear) {
    if (!on_ && beyond_alarm) {
      on_ = true;
      return true;
    }
    if (on_ && within_clear) on_ = false;
    return false;
  }

  // What it has seen (state_archive.hpp).
  template <class Self, class Archive>
  static void visit_state(Self& self, Archive& a) {
    a("on", self.on_);
  }

 private:
  bool on_ = false;
};

}  // namespace grindid::estimation
