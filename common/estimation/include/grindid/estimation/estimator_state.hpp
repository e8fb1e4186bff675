// A snapshot of an estimator's complete state, so that a restarted estimator can carry on
// exactly where a saved one was (checkpoint and resume). Plain data: named values, in the order
// the estimator writes them, plus what says which estimator can take them back (the algorithm,
// a fingerprint of the tuning, the layout version).
//
// Values are doubles; integers and flags are stored exactly (integers up to 2^53). How the
// parts of an estimator list what they save: state_archive.hpp.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace grindid::estimation {

struct EstimatorConfig;

struct EstimatorState {
  // Bumped whenever the meaning of a saved name changes; names added or removed are caught by
  // the layout check anyway.
  static constexpr std::uint32_t kLayoutVersion = 1;

  struct Entry {
    std::string name;
    double value = 0.0;
  };

  std::string algorithm;                 // config.algorithm of the estimator that saved it
  std::uint64_t config_fingerprint = 0;  // estimation::config_fingerprint of its config
  std::uint32_t layout_version = kLayoutVersion;
  std::vector<Entry> entries;
};

// A 64-bit hash of every field of the config except the instance id: two configs with the same
// fingerprint make estimators that compute the same thing.
std::uint64_t config_fingerprint(const EstimatorConfig& config);

// Thrown when a state does not fit the estimator it is restored into; the message says why.
class StateMismatch : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace grindid::estimation
