// A checkpoint of a real estimator after a few updates, for the format and file tests.
#pragma once

#include <cmath>
#include <limits>

#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::checkpoint::testing {

inline Checkpoint sample_checkpoint() {
  estimation::EstimatorConfig config;
  config.id = "ukf 1/%odd\nid";
  config.algorithm = "ukf-n";
  auto estimator = estimation::make_estimator(config);
  for (int k = 0; k < 300; ++k) {
    const double t = k / 512.0;
    const double x = 1.2e-3 + 1.0e-4 * std::sin(2.0 * 3.14159 * 53.75 * t);
    const double v = 1.0e-4 * 2.0 * 3.14159 * 53.75 * std::cos(2.0 * 3.14159 * 53.75 * t);
    estimator->update({t, x, v, 1.6e4 * x + 220.0 * x * v});
  }
  Checkpoint c;
  c.estimator_id = config.id;
  c.stream.source_id = "sim-7";
  c.stream.epoch = 1766250000123456;
  c.stream.first_seq = 0;
  c.stream.last_seq = 299;
  c.stream.last_utc_s = 1.8e9 + 0.25;
  c.stream.received = 300;
  c.stream.missed = 2;
  c.state = estimator->save_state();
  return c;
}

}  // namespace grindid::checkpoint::testing
