// input.force_offset: auto follows a drifting offset through the contacts, none leaves the
// force alone, a number is subtracted as it is.
#include "grindid/preprocess/force_tare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "preprocess_test_support.hpp"

namespace grindid::preprocess {
namespace {

constexpr double kRate = 512.0;
constexpr double kRun = 30.0;  // s

// 1.5 s in contact, 1.5 s out, starting out of contact.
bool contact_at(double t) {
  return std::fmod(t, 3.0) >= 1.5;
}
// A charge amplifier's drift: 2 N at the start, 3 N more by the end of the run.
double offset_at(double t) {
  return 2.0 + 3.0 * t / kRun;
}
// The true contact force: 40 N with a 53.75 Hz ripple.
double force_at(double t) {
  return contact_at(t) ? 40.0 + 4.0 * std::sin(test::kTwoPi * 53.75 * t) : 0.0;
}

PreprocessConfig penetration_and_force(ForceOffset offset) {
  PreprocessConfig c;
  c.channels.penetration = c.channels.velocity = c.channels.force = true;
  c.force_offset = offset;
  return c;
}

std::vector<ProcessedSample> run(const PreprocessConfig& c, bool with_noise) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  return test::run(c, static_cast<std::size_t>(kRun * kRate), kRate, [&](RawSample& s) {
    const double t = s.time_s;
    s.penetration_m = contact_at(t) ? 5e-5 : -1e-4;
    s.velocity_mps = 0.0;
    s.force_n = force_at(t) + offset_at(t) + (with_noise ? noise(rng) : 0.0);
  });
}

TEST(ForceTare, AutoFollowsADriftingOffsetThroughTheContacts) {
  ForceOffset automatic;
  automatic.mode = ForceOffset::Mode::kAuto;
  const auto out = run(penetration_and_force(automatic), true);
  double worst_in = 0.0, worst_out = 0.0, sum_in = 0.0;
  std::size_t in = 0;
  for (const auto& s : out) {
    if (s.time_s < 3.0) continue;  // the first out-of-contact stretch teaches the tracker
    const double error = s.force_offset_n - offset_at(s.time_s);
    if (contact_at(s.time_s)) {
      worst_in = std::max(worst_in, std::abs(error));
      sum_in += error;
      ++in;
    } else {
      worst_out = std::max(worst_out, std::abs(error));
    }
    ASSERT_EQ(s.in_contact, contact_at(s.time_s)) << s.time_s;
  }
  // 3 N of drift, 0.05 N of noise: the offset is known to a few hundredths of a newton,
  // also in the middle of a contact, where it is extrapolated.
  EXPECT_LT(worst_out, 0.05);
  EXPECT_LT(worst_in, 0.05);
  EXPECT_LT(std::abs(sum_in / static_cast<double>(in)), 0.01);
}

TEST(ForceTare, AutoLearnsAnOffsetAboveTheContactThreshold) {
  // Force only (no x to tell contact): a 2 N offset is above contact_min_force_n (0.5 N), yet
  // the first sample seeds the tare, so the first contact is found where it is.
  PreprocessConfig c;
  c.channels.force = true;
  c.force_offset.mode = ForceOffset::Mode::kAuto;
  const auto out = test::run(c, static_cast<std::size_t>(kRun * kRate), kRate, [](RawSample& s) {
    s.force_n = force_at(s.time_s) + offset_at(s.time_s);
  });
  std::size_t wrong = 0;
  for (const auto& s : out) wrong += s.in_contact != contact_at(s.time_s) ? 1 : 0;
  EXPECT_LT(wrong, 5u);
  EXPECT_NEAR(out.back().force_offset_n, offset_at(out.back().time_s), 0.05);
}

TEST(ForceTare, NoneAndFixedModes) {
  const auto none = run(penetration_and_force({}), false);
  ForceOffset fixed;
  fixed.mode = ForceOffset::Mode::kFixed;
  fixed.fixed_n = 2.5;
  const auto fixed_out = run(penetration_and_force(fixed), false);
  ASSERT_EQ(none.size(), fixed_out.size());
  for (std::size_t i = 0; i < none.size(); ++i) {
    const double t = none[i].time_s;
    const double raw = force_at(t) + offset_at(t);
    ASSERT_NEAR(none[i].force_n, raw, 1e-12);
    ASSERT_EQ(none[i].force_offset_n, 0.0);
    ASSERT_NEAR(fixed_out[i].force_n, raw - 2.5, 1e-12);
    ASSERT_EQ(fixed_out[i].force_offset_n, 2.5);
  }
}

TEST(ForceTare, ExtrapolatesTheLineItFitted) {
  ForceOffset automatic;
  automatic.mode = ForceOffset::Mode::kAuto;
  ForceTare tare(automatic, 4.0, 100.0);
  EXPECT_EQ(tare.offset(0.0), 0.0);
  for (int i = 0; i < 200; ++i) tare.observe(i / 100.0, 1.0 + 0.5 * i / 100.0);
  EXPECT_NEAR(tare.offset(1.99), 1.995, 1e-9);
  EXPECT_NEAR(tare.offset(3.0), 2.5, 1e-9);  // a second into a contact
  ForceTare none({}, 4.0, 100.0);
  none.observe(0.0, 7.0);
  EXPECT_EQ(none.offset(0.0), 0.0);
  EXPECT_EQ(none.observations(), 0u);
}

}  // namespace
}  // namespace grindid::preprocess
