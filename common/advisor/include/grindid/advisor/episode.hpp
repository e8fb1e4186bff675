// One condition of one rule over sample time: advised once it has held for hold_s, and not again
// until it was re-armed (the condition ended, or for some rules came well back).
#pragma once

namespace grindid::advisor {

class Episode {
 public:
  // The condition at this sample; true when it is to be advised now.
  bool update(bool holds, double stamp_s, double hold_s) {
    if (!holds) {
      holding_ = false;
      return false;
    }
    if (!holding_) {
      holding_ = true;
      since_s_ = stamp_s;
    }
    if (advised_ || stamp_s - since_s_ < hold_s) return false;
    advised_ = true;
    return true;
  }
  // The next time the condition holds long enough is a new episode.
  void rearm() { advised_ = false; }

 private:
  bool holding_ = false;
  double since_s_ = 0.0;
  bool advised_ = false;
};

}  // namespace grindid::advisor
