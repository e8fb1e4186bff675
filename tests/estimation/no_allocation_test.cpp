// update() must not touch the heap (it runs at 512 Hz per estimator in the service loop).
// The global allocation functions of this test program count calls while armed.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "contact_signal.hpp"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace grindid::estimation::testing {
namespace {

TEST(NoAllocation, UpdateDoesNotAllocateForAnyAlgorithm) {
  std::vector<ContactMeasurement> data;
  ContactSignal signal(4);
  signal.gap(data, 0.2);
  signal.contact(data, {1.64e4, 222.2, 1.0}, 2.0);
  data[600].force_n += 3.0;  // a gate rejection on the way
  for (const auto& algorithm : known_algorithms()) {
    auto estimator = make_estimator(config_for(algorithm, 1.0));
    g_allocations = 0;
    g_armed = true;
    for (const auto& m : data) estimator->update(m);
    g_armed = false;
    EXPECT_EQ(g_allocations.load(), 0) << algorithm;
    EXPECT_GT(estimator->counters().rejected, 0u) << algorithm;
  }
  // The counter works: a vector allocation while armed is seen.
  g_allocations = 0;
  g_armed = true;
  std::vector<double> probe(16);
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 1);
}

}  // namespace
}  // namespace grindid::estimation::testing
