#include "follower_watch.hpp"

namespace grindid::logger {

FollowerWatch::FollowerWatch(std::chrono::milliseconds after) : after_(after) {}

void FollowerWatch::on_source(const std::string& source_id, Clock::time_point now) {
  sources_.try_emplace(source_id, Source{now});
}

void FollowerWatch::on_estimator(const std::string& estimator_id, const std::string& followed,
                                 Clock::time_point now) {
  estimators_[estimator_id] = Follower{followed, now};
}

void FollowerWatch::on_source_finished(const std::string& source_id) {
  if (const auto found = sources_.find(source_id); found != sources_.end()) {
    found->second.finished = true;
  }
}

std::vector<std::string> FollowerWatch::followers_of(const std::string& source_id,
                                                     Clock::time_point now) const {
  std::vector<std::string> ids;
  for (const auto& [id, follower] : estimators_) {
    // An estimator whose status stopped (it exited or died) follows nothing any more.
    if (follower.source_id == source_id && now - follower.heard <= after_) ids.push_back(id);
  }
  return ids;
}

std::vector<FollowerChange> FollowerWatch::check(Clock::time_point now) {
  std::vector<FollowerChange> changes;
  for (auto& [source_id, source] : sources_) {
    if (source.finished) continue;
    const auto followers = followers_of(source_id, now);
    if (followers.empty() && !source.warned && now - source.first_heard >= after_) {
      source.warned = true;
      std::string others;
      for (const auto& [id, follower] : estimators_) {
        if (follower.source_id.empty() || now - follower.heard > after_) continue;
        others += (others.empty() ? "" : ", ") + id + " follows " + follower.source_id;
      }
      changes.push_back(
          {true, "source " + source_id + ": no estimator follows it (" +
                     (others.empty() ? std::string("no estimator is running") : others) +
                     "); start one with source_id: " + source_id});
    } else if (!followers.empty() && source.warned) {
      source.warned = false;
      std::string names;
      for (const auto& id : followers) names += (names.empty() ? "" : ", ") + id;
      changes.push_back({false, "source " + source_id + ": followed by " + names + " now"});
    }
  }
  return changes;
}

}  // namespace grindid::logger
