// Random datagrams and random arrival orders: the decoder never reads outside its input and
// accepts only exact-size records, and the tracker's books always balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "grindid/netft/rdt_codec.hpp"
#include "grindid/netft/rdt_sequence_tracker.hpp"

namespace grindid::netft {
namespace {

TEST(RdtFuzz, RandomBytesOfRandomSizeDecodeOnlyAtExactSizeAndRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> size(0, 80);
  for (int i = 0; i < 20000; ++i) {
    // Exactly sized heap buffer, so a read past the end is caught by sanitizers/valgrind.
    std::vector<std::uint8_t> data(size(rng));
    for (auto& b : data) b = static_cast<std::uint8_t>(byte(rng));
    const auto record = decode_record(data.data(), data.size());
    ASSERT_EQ(record.has_value(), data.size() == kRecordSize);
    if (record) {
      const auto again = encode_record(*record);
      ASSERT_TRUE(std::equal(again.begin(), again.end(), data.begin()));
    }
    const auto request = decode_request(data.data(), data.size());
    if (request) {
      ASSERT_EQ(data.size(), kRequestSize);
    }
  }
}

TEST(RdtFuzz, TrackerBooksBalanceForAnyArrivalOrder) {
  std::mt19937 rng(11);
  for (int round = 0; round < 200; ++round) {
    const std::uint32_t start = rng();  // any start, wrap included
    const int n = 500;
    std::vector<std::uint32_t> arrivals;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < n; ++i) {
      const double r = u(rng);
      if (i > 0 && r < 0.05) continue;  // lost
      arrivals.push_back(start + static_cast<std::uint32_t>(i));
      if (r > 0.95) arrivals.push_back(start + static_cast<std::uint32_t>(i));  // duplicate
    }
    for (std::size_t i = 1; i + 1 < arrivals.size(); ++i) {
      if (u(rng) < 0.05) std::swap(arrivals[i], arrivals[i + 1]);  // local reordering
    }
    RdtSequenceTracker t;
    std::uint32_t highest = arrivals.front();
    for (auto s : arrivals) {
      t.classify(s);
      if (static_cast<std::int32_t>(s - highest) > 0) highest = s;
    }
    const auto& c = t.counts();
    ASSERT_EQ(c.next + c.duplicates + c.late + c.too_old, arrivals.size());
    ASSERT_EQ(std::uint64_t{highest - arrivals.front()} + 1, c.next + c.late + c.lost)
        << "round " << round;
  }
}

}  // namespace
}  // namespace grindid::netft
