// Checkpoint and resume in the core: a state saved after N samples and restored into a fresh
// estimator makes it answer the next samples bit for bit like the one that saved it, for every
// algorithm with and without the force offset; a state of another algorithm, config or layout
// is refused with a reason and leaves the estimator as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "contact_signal.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/tuning_fields.hpp"

namespace grindid::estimation::testing {
namespace {

// Contacts, a change of b, an outlier burst, a non-finite sample and gaps: every detector and
// monitor has something in it at the checkpoints.
std::vector<ContactMeasurement> eventful_stream() {
  ContactSignal signal(2026);
  std::vector<ContactMeasurement> out;
  const Truth first{1.64e4, 222.2, 1.0};
  const Truth second{1.70e4, 320.0, 1.0};
  signal.engage(out, first, 0.5);
  signal.contact(out, first, 1.5);
  for (std::size_t i = out.size() - 40; i < out.size() - 30; ++i) out[i].force_n += 3.0;
  out[out.size() - 20].force_n = std::nan("");
  signal.gap(out, 0.3);
  signal.contact(out, second, 1.5);
  signal.disengage(out, second, 0.3);
  signal.gap(out, 0.2);
  signal.contact(out, first, 0.8);
  return out;
}

bool same_bits(const Estimate& a, const Estimate& b) {
  const double x[] = {a.stiffness,  a.damping,        a.exponent,          a.stiffness_sd,
                      a.damping_sd, a.exponent_sd,    a.predicted_force_n, a.innovation_n,
                      a.nis,        a.force_offset_n, a.force_offset_sd};
  const double y[] = {b.stiffness,  b.damping,        b.exponent,          b.stiffness_sd,
                      b.damping_sd, b.exponent_sd,    b.predicted_force_n, b.innovation_n,
                      b.nis,        b.force_offset_n, b.force_offset_sd};
  return std::memcmp(x, y, sizeof x) == 0 && a.flags == b.flags;
}

bool same_counters(const EstimatorCounters& a, const EstimatorCounters& b) {
  return a.updates == b.updates && a.skipped == b.skipped && a.rejected == b.rejected &&
         a.repaired == b.repaired && a.reopened == b.reopened && a.saturated == b.saturated &&
         a.nis_alarms == b.nis_alarms && a.correlation_alarms == b.correlation_alarms;
}

using AlgorithmAndOffset = std::tuple<std::string, bool>;

EstimatorConfig config_of(const AlgorithmAndOffset& param) {
  EstimatorConfig config = config_for(std::get<0>(param), 1.0);
  config.estimate_force_offset = std::get<1>(param);
  return config;
}

class StateRestore : public ::testing::TestWithParam<AlgorithmAndOffset> {};

TEST_P(StateRestore, ARestoredEstimatorAnswersBitForBitLikeTheOneThatSavedIt) {
  const auto stream = eventful_stream();
  const EstimatorConfig config = config_of(GetParam());
  // Mid-contact after the outliers, in a gap, just after a new contact, near the end.
  for (const std::size_t checkpoint :
       {std::size_t{1020}, std::size_t{1100}, std::size_t{1170}, stream.size() - 100}) {
    SCOPED_TRACE("checkpoint after " + std::to_string(checkpoint) + " samples");
    auto original = make_estimator(config);
    for (std::size_t i = 0; i < checkpoint; ++i) original->update(stream[i]);
    const EstimatorState saved = original->save_state();
    EXPECT_EQ(saved.algorithm, config.algorithm);
    EXPECT_EQ(saved.layout_version, EstimatorState::kLayoutVersion);

    auto resumed = make_estimator(config);
    resumed->restore_state(saved);
    EXPECT_TRUE(same_counters(resumed->counters(), original->counters()));
    EXPECT_TRUE(same_bits(resumed->current(), original->current()));
    std::size_t differing = 0;
    for (std::size_t i = checkpoint; i < stream.size(); ++i) {
      if (!same_bits(resumed->update(stream[i]), original->update(stream[i]))) ++differing;
    }
    EXPECT_EQ(differing, 0u) << "of " << stream.size() - checkpoint << " estimates";
    EXPECT_TRUE(same_counters(resumed->counters(), original->counters()));
  }
}

// The comparison above can fail: a fresh estimator (no restore) answers differently.
TEST_P(StateRestore, WithoutTheStateAFreshEstimatorAnswersDifferently) {
  const auto stream = eventful_stream();
  const EstimatorConfig config = config_of(GetParam());
  auto original = make_estimator(config);
  for (std::size_t i = 0; i < 1020; ++i) original->update(stream[i]);
  auto fresh = make_estimator(config);
  std::size_t differing = 0;
  for (std::size_t i = 1020; i < 1100; ++i) {
    if (!same_bits(fresh->update(stream[i]), original->update(stream[i]))) ++differing;
  }
  EXPECT_GT(differing, 0u);
}

TEST_P(StateRestore, EveryEntryHasANameAndTheNamesAreUnique) {
  auto estimator = make_estimator(config_of(GetParam()));
  const EstimatorState state = estimator->save_state();
  ASSERT_GT(state.entries.size(), 20u);
  for (std::size_t i = 0; i < state.entries.size(); ++i) {
    EXPECT_FALSE(state.entries[i].name.empty());
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(state.entries[i].name, state.entries[j].name);
  }
}

std::string param_name(const ::testing::TestParamInfo<AlgorithmAndOffset>& info) {
  std::string name = std::get<0>(info.param) + (std::get<1>(info.param) ? "_offset" : "");
  for (auto& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    EveryAlgorithm, StateRestore,
    ::testing::Values(AlgorithmAndOffset{"ukf", false}, AlgorithmAndOffset{"ukf", true},
                      AlgorithmAndOffset{"ukf-n", false}, AlgorithmAndOffset{"ukf-n", true},
                      AlgorithmAndOffset{"rls", false}, AlgorithmAndOffset{"rls", true},
                      AlgorithmAndOffset{"rls-log", false}),
    param_name);

// A state after some updates, and a fresh estimator of the same config to restore it into.
struct SavedAndTarget {
  EstimatorState saved;
  std::unique_ptr<Estimator> target;
};

SavedAndTarget saved_ukf(const EstimatorConfig& target_config) {
  const auto stream = eventful_stream();
  auto source = make_estimator(config_for("ukf", 1.0));
  for (std::size_t i = 0; i < 800; ++i) source->update(stream[i]);
  return {source->save_state(), make_estimator(target_config)};
}

// The target must be exactly as it was after a refused restore.
void expect_refused(SavedAndTarget& case_, const EstimatorState& state, const std::string& why) {
  const EstimatorState before = case_.target->save_state();
  try {
    case_.target->restore_state(state);
    ADD_FAILURE() << "restore_state accepted a state it should refuse (" << why << ")";
  } catch (const StateMismatch& error) {
    EXPECT_NE(std::string(error.what()).find(why), std::string::npos) << error.what();
  }
  const EstimatorState after = case_.target->save_state();
  ASSERT_EQ(after.entries.size(), before.entries.size());
  for (std::size_t i = 0; i < after.entries.size(); ++i) {
    EXPECT_EQ(std::memcmp(&after.entries[i].value, &before.entries[i].value, sizeof(double)), 0)
        << after.entries[i].name;
  }
}

TEST(StateRestoreRefuses, AStateOfAnotherAlgorithm) {
  auto case_ = saved_ukf(config_for("rls", 1.0));
  expect_refused(case_, case_.saved, "algorithm 'ukf', not 'rls'");
}

TEST(StateRestoreRefuses, AStateSavedWithAnotherTuning) {
  EstimatorConfig other = config_for("ukf", 1.0);
  other.force_noise_sd *= 2.0;
  auto case_ = saved_ukf(other);
  expect_refused(case_, case_.saved, "config fingerprint differs");
}

TEST(StateRestoreRefuses, AStateWithAndWithoutTheForceOffset) {
  EstimatorConfig other = config_for("ukf", 1.0);
  other.estimate_force_offset = true;
  auto case_ = saved_ukf(other);
  expect_refused(case_, case_.saved, "config fingerprint differs");
}

TEST(StateRestoreRefuses, AnotherLayoutVersion) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  state.layout_version += 1;
  expect_refused(case_, state, "layout version");
}

TEST(StateRestoreRefuses, ATruncatedState) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  state.entries.pop_back();
  expect_refused(case_, state, "ends before");
}

TEST(StateRestoreRefuses, AStateWithAnExtraEntry) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  state.entries.push_back({"extra", 1.0});
  expect_refused(case_, state, "unexpected entry");
}

TEST(StateRestoreRefuses, ARenamedEntry) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  state.entries[3].name = "renamed";
  expect_refused(case_, state, "expects '" + case_.saved.entries[3].name + "'");
}

TEST(StateRestoreRefuses, AnIntegerThatIsNotOne) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  ASSERT_EQ(state.entries[0].name, "counters.updates");
  state.entries[0].value = 1.5;
  expect_refused(case_, state, "counters.updates is not a non-negative integer");
  state.entries[0].value = -1.0;
  expect_refused(case_, state, "counters.updates is not a non-negative integer");
}

TEST(StateRestoreRefuses, AFlagThatIsNotZeroOrOne) {
  auto case_ = saved_ukf(config_for("ukf", 1.0));
  EstimatorState state = case_.saved;
  bool found = false;
  for (auto& entry : state.entries) {
    if (entry.name == "seen_contact") {
      entry.value = 2.0;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  expect_refused(case_, state, "seen_contact is not 0 or 1");
}

TEST(ConfigFingerprint, IgnoresTheIdAndSeesEveryTuningChange) {
  const EstimatorConfig base = config_for("ukf-n", 1.0);
  EstimatorConfig renamed = base;
  renamed.id = "another";
  EXPECT_EQ(config_fingerprint(base), config_fingerprint(renamed));
  EstimatorConfig tuned = base;
  tuned.change_detection_samples += 1;
  EXPECT_NE(config_fingerprint(base), config_fingerprint(tuned));
  tuned = base;
  tuned.initial_damping = std::nextafter(tuned.initial_damping, 1e9);
  EXPECT_NE(config_fingerprint(base), config_fingerprint(tuned));
  tuned = base;
  tuned.algorithm = "rls-log";
  EXPECT_NE(config_fingerprint(base), config_fingerprint(tuned));
}

// Each field of the one tuning list, changed alone, changes the fingerprint: so a checkpoint
// of one tuning is never resumed under another, whichever field differs.
TEST(ConfigFingerprint, EveryTuningFieldCounts) {
  const EstimatorConfig base = config_for("ukf", 1.0);
  std::vector<std::string> names;
  for_each_tuning_field(base,
                        [&names](const char* name, const auto&) { names.emplace_back(name); });
  ASSERT_GE(names.size(), 30u);
  for (std::size_t index = 0; index < names.size(); ++index) {
    EstimatorConfig tuned = base;
    std::size_t visited = 0;
    for_each_tuning_field(tuned, [&](const char*, auto& value) {
      if (visited++ != index) return;
      using Value = std::decay_t<decltype(value)>;
      if constexpr (std::is_same_v<Value, bool>) {
        value = !value;
      } else if constexpr (std::is_same_v<Value, int>) {
        value += 1;
      } else {
        value = std::nextafter(value, 1e300);
      }
    });
    EXPECT_NE(config_fingerprint(base), config_fingerprint(tuned)) << names[index];
  }
}

}  // namespace
}  // namespace grindid::estimation::testing
