// Warns about a source that no estimator follows. An estimator without a source_id follows the
// first source it hears, so with two cells on one domain the second one may get no estimator at
// all; nobody else would say so. The logger hears every source and every estimator's status
// (which names the source it follows), so it is the one to tell.
// Plain C++, not thread-safe: the logger's thread feeds and checks it.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace grindid::logger {

struct FollowerChange {
  bool unfollowed = false;  // true: the warning; false: followed again
  std::string message;
};

class FollowerWatch {
 public:
  using Clock = std::chrono::steady_clock;

  // after: how long a source may go unfollowed before the warning; more than a few status
  // periods (1 s), so an estimator that is still starting is not taken for missing.
  explicit FollowerWatch(std::chrono::milliseconds after = std::chrono::seconds(5));

  void on_source(const std::string& source_id, Clock::time_point now);
  // followed: the source the estimator's status names (empty before its first sample).
  void on_estimator(const std::string& estimator_id, const std::string& followed,
                    Clock::time_point now);
  // A source that finished needs no follower any more.
  void on_source_finished(const std::string& source_id);

  // One line per change since the last call: "source X: no estimator follows it ..." once
  // when it has gone unfollowed for `after`, and "source X: followed by ... now" when one
  // takes it up again.
  std::vector<FollowerChange> check(Clock::time_point now);

 private:
  struct Source {
    Clock::time_point first_heard;
    bool finished = false;
    bool warned = false;
  };
  struct Follower {
    std::string source_id;
    Clock::time_point heard;
  };
  std::vector<std::string> followers_of(const std::string& source_id, Clock::time_point now) const;

  std::chrono::milliseconds after_;
  std::map<std::string, Source> sources_;
  std::map<std::string, Follower> estimators_;
};

}  // namespace grindid::logger
