// Cost of one estimator update on realistic in-contact data (precomputed, cycled), per
// algorithm: the steady path, the change-detector reopen path (a step in h every K samples) and
// the covariance repair path. Build Release; run e.g. grindid-bench --benchmark_repetitions=5.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "contact_signal.hpp"
#include "grindid/estimation/estimator_base.hpp"

namespace {

using grindid::estimation::ContactMeasurement;
using grindid::estimation::EstimatorBase;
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

// In contact throughout, h alternating between 1.79e4 and 1.1 x that every `period` samples at
// one static penetration (the force steps by 10 %, ~2 N = 80 sd): each step is confirmed by the
// change detector after its 64-sample window and reopens the covariance.
const std::vector<ContactMeasurement>& stepped_data(int period) {
  static std::vector<ContactMeasurement> d;
  static int built_for = 0;
  if (built_for != period) {
    d.clear();
    built_for = period;
    testing::ContactSignal signal(43);
    const testing::Truth low{1.79e4, 257.8, 1.0};
    testing::Truth high = low;
    high.stiffness *= 1.1;
    const double x0 = 20.0 / low.stiffness;
    const double seconds = period / 512.0;
    for (int step = 0; step < 4096 / period; ++step) {
      signal.contact_at(d, step % 2 == 0 ? low : high, seconds, x0);
    }
  }
  return d;
}

// The change-detector reopen path: ns per update over a stream with a step in h every K
// samples (the counter says how many updates reopened).
void bench_reopen(benchmark::State& state, const std::string& algorithm) {
  const int period = static_cast<int>(state.range(0));
  const auto& data = stepped_data(period);
  auto estimator = make_estimator(testing::config_for(algorithm, 1.0));
  for (const auto& m : data) estimator->update(m);  // past the first contact's convergence
  const auto reopened_before = estimator->counters().reopened;
  const auto updates_before = estimator->counters().updates;
  std::size_t i = 0;
  for (auto _ : state) {
    auto estimate = estimator->update(data[i]);
    benchmark::DoNotOptimize(estimate);
    if (++i == data.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  const auto& c = estimator->counters();
  state.counters["reopened_per_1k"] =
      1000.0 * double(c.reopened - reopened_before) / double(state.iterations());
  state.counters["updated_fraction"] =
      double(c.updates - updates_before) / double(state.iterations());
}

// The covariance repair path: each iteration overwrites the internal covariance with a
// symmetric indefinite matrix (eigenvalues -1 and 3 in the h-b block, as in the robustness
// test), so the update must repair it before fusing. bench_inject is the same with a valid
// covariance: the difference of the two is the repair.
void bench_covariance(benchmark::State& state, const std::string& algorithm, bool broken) {
  const auto& data = contact_data(1.0);
  auto estimator = make_estimator(testing::config_for(algorithm, 1.0));
  for (const auto& m : data) estimator->update(m);
  auto& base = dynamic_cast<EstimatorBase&>(*estimator);
  const int dim = static_cast<int>(base.parameter_covariance().rows());
  Eigen::MatrixXd injected = Eigen::MatrixXd::Identity(dim, dim);
  if (broken) injected(0, 1) = injected(1, 0) = 2.0;
  std::size_t i = 0;
  for (auto _ : state) {
    base.inject_internal_covariance(injected);
    auto estimate = estimator->update(data[i]);
    benchmark::DoNotOptimize(estimate);
    if (++i == data.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["repaired_fraction"] =
      double(estimator->counters().repaired) / double(state.iterations());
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
// Reopen path, K = 256 samples (0.5 s) between steps.
BENCHMARK_CAPTURE(bench_reopen, ukf, std::string("ukf"))->Arg(256);
BENCHMARK_CAPTURE(bench_reopen, ukf_n, std::string("ukf-n"))->Arg(256);
BENCHMARK_CAPTURE(bench_reopen, rls, std::string("rls"))->Arg(256);
BENCHMARK_CAPTURE(bench_reopen, rls_log, std::string("rls-log"))->Arg(256);
// Repair path, and its baseline (the same injection of a valid covariance).
BENCHMARK_CAPTURE(bench_covariance, repair_ukf, std::string("ukf"), true);
BENCHMARK_CAPTURE(bench_covariance, repair_ukf_n, std::string("ukf-n"), true);
BENCHMARK_CAPTURE(bench_covariance, repair_rls, std::string("rls"), true);
BENCHMARK_CAPTURE(bench_covariance, repair_rls_log, std::string("rls-log"), true);
BENCHMARK_CAPTURE(bench_covariance, inject_ukf, std::string("ukf"), false);
BENCHMARK_CAPTURE(bench_covariance, inject_ukf_n, std::string("ukf-n"), false);
BENCHMARK_CAPTURE(bench_covariance, inject_rls, std::string("rls"), false);
BENCHMARK_CAPTURE(bench_covariance, inject_rls_log, std::string("rls-log"), false);

}  // namespace

BENCHMARK_MAIN();
