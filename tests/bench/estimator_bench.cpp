// Cost of one estimator update on realistic in-contact data (precomputed, cycled), per
// algorithm. Build Release; run e.g. grindid-bench --benchmark_repetitions=5.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "contact_signal.hpp"

namespace {

using grindid::estimation::ContactMeasurement;
using grindid::estimation::make_estimator;
namespace testing = grindid::estimation::testing;

const std::vector<ContactMeasurement>& contact_data(double n) {
  static std::vector<ContactMeasurement> data[2];
  auto& d = data[n == 1.0 ? 0 : 1];
  if (d.empty()) {
    testing::ContactSignal signal(42);
    signal.contact(d, {1.79e4, 257.8, n}, 8.0);  // 4096 samples, all in contact
  }
  return d;
}

void bench_update(benchmark::State& state, const std::string& algorithm, double n,
                  bool estimate_force_offset = false) {
  const auto& data = contact_data(n);
  auto config = testing::config_for(algorithm, n);
  config.estimate_force_offset = estimate_force_offset;
  auto estimator = make_estimator(config);
  for (const auto& m : data) estimator->update(m);  // converge first: steady-state cost
  std::size_t i = 0;
  for (auto _ : state) {
    auto estimate = estimator->update(data[i]);
    benchmark::DoNotOptimize(estimate);
    if (++i == data.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["updated_fraction"] =
      double(estimator->counters().updates) /
      double(estimator->counters().updates + estimator->counters().rejected +
             estimator->counters().skipped);
}

BENCHMARK_CAPTURE(bench_update, ukf, std::string("ukf"), 1.0);
BENCHMARK_CAPTURE(bench_update, ukf_n, std::string("ukf-n"), 1.0);
BENCHMARK_CAPTURE(bench_update, rls, std::string("rls"), 1.0);
BENCHMARK_CAPTURE(bench_update, rls_log, std::string("rls-log"), 1.0);
BENCHMARK_CAPTURE(bench_update, ukf_exponent_1_5, std::string("ukf"), 1.5);
BENCHMARK_CAPTURE(bench_update, ukf_n_exponent_1_5, std::string("ukf-n"), 1.5);
BENCHMARK_CAPTURE(bench_update, rls_exponent_1_5, std::string("rls"), 1.5);
BENCHMARK_CAPTURE(bench_update, rls_log_exponent_1_5, std::string("rls-log"), 1.5);
// With the force-offset state (estimate_force_offset: true).
BENCHMARK_CAPTURE(bench_update, ukf_force_offset, std::string("ukf"), 1.0, true);
BENCHMARK_CAPTURE(bench_update, ukf_n_force_offset, std::string("ukf-n"), 1.0, true);
BENCHMARK_CAPTURE(bench_update, rls_force_offset, std::string("rls"), 1.0, true);

}  // namespace

BENCHMARK_MAIN();
