#include <gtest/gtest.h>

#include <vector>

#include "grindid/dds/batches.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::dds {
namespace {

ContactSampleMsg sample(std::uint64_t seq) {
  ContactSampleMsg s;
  s.source_id("sim-7");
  s.epoch(1766250000123456);
  s.seq(seq);
  s.stamp_s(0.5 + seq / 512.0);
  s.penetration_m(1e-3 + seq * 1e-6);
  s.velocity_mps(-0.02);
  s.force_n(31.0 + seq);
  s.power_setpoint_w(1500.0);
  s.in_contact(seq % 2 == 0);
  s.utc_s(1.7e9 + seq);
  return s;
}

ContactBatchMsg batch_of(std::uint64_t first_seq, std::size_t count) {
  ContactBatchMsg batch;
  batch.source_id("sim-7");
  batch.epoch(1766250000123456);
  batch.first_seq(first_seq);
  for (std::size_t i = 0; i < count; ++i) batch.points().push_back(to_point(sample(first_seq + i)));
  return batch;
}

TEST(ContactBatches, EverySampleComesBackAsItWasWithItsSeq) {
  const auto batch = batch_of(40, 5);
  std::vector<ContactSampleMsg> out;
  for_each_sample(batch, [&](const ContactSampleMsg& s) { out.push_back(s); });
  ASSERT_EQ(out.size(), 5u);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], sample(40 + i)) << i;
  EXPECT_FALSE(batch_problem(batch));
}

TEST(ContactBatches, EmptyOrOverflowingBatchesAreRefused) {
  EXPECT_TRUE(batch_problem(batch_of(0, 0)));
  EXPECT_TRUE(batch_problem(batch_of(kMaxSeq, 2)));
  EXPECT_FALSE(batch_problem(batch_of(kMaxSeq, 1)));
  auto old_epoch = batch_of(0, 1);
  old_epoch.epoch(kMaxSeq + 1);
  EXPECT_TRUE(batch_problem(old_epoch));
}

EstimateMsg estimate(std::uint64_t seq, std::uint32_t flags) {
  EstimateMsg e;
  e.estimator_id("ukf");
  e.algorithm("ukf");
  e.source_id("sim-7");
  e.epoch(1766250000123456);
  e.seq(seq);
  e.stamp_s(seq / 512.0);
  e.stiffness(1.8e4 + seq);
  e.damping(250.0);
  e.exponent(1.0);
  e.stiffness_sd(10.0);
  e.damping_sd(3.0);
  e.predicted_force_n(30.0);
  e.innovation_n(0.5);
  e.nis(0.2);
  e.flags(flags);
  e.update_ns(100);
  return e;
}

constexpr std::uint32_t kSkip = estimation::kSkippedNoContact;
constexpr std::uint32_t kFused = estimation::kUpdated;

struct Answers {
  std::vector<EstimateMsg> estimates;
  std::vector<SkippedRunMsg> runs;
  std::vector<std::uint64_t> order;  // first seq of each answer as it came
};

Answers answers_of(const EstimateBatchMsg& batch) {
  Answers a;
  for_each_answer(
      batch,
      [&](const EstimateMsg& e) {
        a.estimates.push_back(e);
        a.order.push_back(e.seq());
      },
      [&](const SkippedRunMsg& r) {
        a.runs.push_back(r);
        a.order.push_back(r.first_seq());
      });
  return a;
}

TEST(EstimateBatches, SkipsBecomeRunsAndEstimatesComeBackWhole) {
  EstimateBatcher batcher;
  const std::vector<std::uint32_t> flags = {
      kSkip, kSkip, kSkip, kFused, kFused, kSkip, kSkip, kSkip | estimation::kResumed, kFused};
  for (std::size_t i = 0; i < flags.size(); ++i)
    ASSERT_TRUE(batcher.add(estimate(10 + i, flags[i])));
  EXPECT_EQ(batcher.answered(), flags.size());
  const auto& batch = batcher.batch();
  EXPECT_FALSE(batch_problem(batch));
  const auto a = answers_of(batch);
  ASSERT_EQ(a.runs.size(), 3u);  // the resumed skip has other flags: a run of its own
  EXPECT_EQ(a.runs[0].first_seq(), 10u);
  EXPECT_EQ(a.runs[0].count(), 3u);
  EXPECT_EQ(a.runs[1].first_seq(), 15u);
  EXPECT_EQ(a.runs[1].count(), 2u);
  EXPECT_EQ(a.runs[2].count(), 1u);
  EXPECT_EQ(a.runs[2].flags(), kSkip | estimation::kResumed);
  ASSERT_EQ(a.estimates.size(), 3u);
  EXPECT_EQ(a.estimates[0], estimate(13, kFused));
  EXPECT_EQ(a.estimates[2], estimate(18, kFused));
  EXPECT_EQ(a.order, (std::vector<std::uint64_t>{10, 13, 14, 15, 17, 18}));
}

TEST(EstimateBatches, AnswersOfAnotherStreamOrAnOlderSeqStartANewBatch) {
  EstimateBatcher batcher(2);
  ASSERT_TRUE(batcher.add(estimate(5, kFused)));
  auto other = estimate(6, kFused);
  other.epoch(other.epoch() + 1);
  EXPECT_FALSE(batcher.add(other));
  other = estimate(6, kFused);
  other.estimator_id("rls");
  EXPECT_FALSE(batcher.add(other));
  EXPECT_FALSE(batcher.add(estimate(5, kFused)));
  ASSERT_TRUE(batcher.add(estimate(7, kFused)));  // a gap in seqs is allowed
  EXPECT_FALSE(batcher.add(estimate(8, kFused))) << "full";
  ASSERT_TRUE(batcher.add(estimate(8, kSkip))) << "runs have their own room";
  batcher.clear();
  EXPECT_TRUE(batcher.empty());
  EXPECT_TRUE(batcher.add(other));
  EXPECT_EQ(batcher.batch().estimator_id(), "rls");
}

TEST(EstimateBatches, SkipsCanTravelAsEstimates) {
  EstimateBatcher batcher(8, EstimateBatcher::Skips::kAsEstimates);
  for (std::uint64_t seq = 0; seq < 4; ++seq) ASSERT_TRUE(batcher.add(estimate(seq, kSkip)));
  EXPECT_TRUE(batcher.batch().skipped().empty());
  ASSERT_EQ(batcher.batch().estimates().size(), 4u);
  EXPECT_EQ(answers_of(batcher.batch()).estimates[3], estimate(3, kSkip));
}

TEST(EstimateBatches, HostileBatchesAreNamed) {
  EstimateBatchMsg batch;
  EXPECT_TRUE(batch_problem(batch)) << "empty";
  SkippedRunMsg run;
  run.first_seq(10);
  run.count(0);
  batch.skipped().push_back(run);
  EXPECT_TRUE(batch_problem(batch)) << "a run of nothing";
  batch.skipped()[0].count(5);
  EXPECT_FALSE(batch_problem(batch));
  EstimatePointMsg inside;
  inside.seq(12);
  batch.estimates().push_back(inside);
  EXPECT_TRUE(batch_problem(batch)) << "seq 12 is in the run too";
  batch.estimates()[0].seq(15);
  EXPECT_FALSE(batch_problem(batch));
  EstimatePointMsg earlier;
  earlier.seq(3);
  batch.estimates().push_back(earlier);
  EXPECT_TRUE(batch_problem(batch)) << "estimates out of seq order";
  batch.estimates().pop_back();
  batch.skipped()[0].count(kMaxSeq);
  EXPECT_TRUE(batch_problem(batch)) << "past 2^63";
}

}  // namespace
}  // namespace grindid::dds
