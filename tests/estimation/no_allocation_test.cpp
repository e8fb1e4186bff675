// update() must not touch the heap (it runs at 512 Hz per estimator in the service loop).
// The global allocation functions of this test program count calls while armed. Eigen's
// dynamic matrices do not go through operator new but through malloc, so with glibc malloc,
// calloc and realloc are counted too (EIGEN_RUNTIME_NO_MALLOC would only assert, and asserts
// are off in the Release build the suite runs in). Under AddressSanitizer, which owns malloc
// (memory from a replaced malloc would reach ASan's free), its allocation hook counts instead.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "contact_signal.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define GRINDID_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRINDID_TEST_ASAN 1
#endif
#endif
#if defined(GRINDID_TEST_ASAN)
// From the sanitizers' allocator interface (declared here: gcc does not ship the header).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};
// The probes below store their buffer here, so the compiler cannot drop their allocation (it may
// elide new/delete and malloc/free pairs when they are the standard ones, as under ASan).
const void* volatile g_sink = nullptr;
}  // namespace

#if defined(GRINDID_TEST_ASAN)
namespace {
// Called by ASan for every malloc, calloc, realloc and operator new.
void count_allocation(const volatile void*, std::size_t) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
void ignore_free(const volatile void*) {}  // the interface installs only both hooks together
[[maybe_unused]] const int g_hook_installed =
    __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
void* operator new(std::size_t size) {
#if !defined(__GLIBC__)  // with glibc the malloc below counts it
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
#endif
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
#if defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(p, size);
}
}
#endif
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#endif  // GRINDID_TEST_ASAN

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
  g_sink = probe.data();
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 1);
#if defined(__GLIBC__) || defined(GRINDID_TEST_ASAN)
  // ... and so is an Eigen heap matrix (malloc, not operator new).
  g_allocations = 0;
  g_armed = true;
  const Eigen::MatrixXd heap = Eigen::MatrixXd::Random(8, 8);
  g_sink = heap.data();
  g_armed = false;
  EXPECT_TRUE(heap.allFinite());
  EXPECT_GE(g_allocations.load(), 1);
#endif
}

}  // namespace
}  // namespace grindid::estimation::testing
