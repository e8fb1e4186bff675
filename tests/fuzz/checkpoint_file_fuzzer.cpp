// libFuzzer target: the estimator checkpoint parser (grindid/checkpoint/checkpoint.hpp), and
// what the estimator does with an accepted file: restore its state into an estimator of its
// algorithm. CheckpointError (a malformed file), StateMismatch and an unknown algorithm
// (std::invalid_argument from make_estimator) are the designed answers. An accepted file must
// format and parse back to the same text.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_failure.hpp"
#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/estimation/estimator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  grindid::checkpoint::Checkpoint checkpoint;
  try {
    checkpoint = grindid::checkpoint::parse_checkpoint(text);
  } catch (const grindid::checkpoint::CheckpointError&) {
    return 0;  // a clear refusal saying what and where
  } catch (...) {
    grindid::fuzz::unexpected_exception("parse_checkpoint");
  }
  try {
    const std::string formatted = grindid::checkpoint::format_checkpoint(checkpoint);
    if (grindid::checkpoint::format_checkpoint(grindid::checkpoint::parse_checkpoint(formatted)) !=
        formatted) {
      std::fprintf(stderr, "an accepted checkpoint does not read back to the same text\n");
      std::abort();
    }
  } catch (...) {
    grindid::fuzz::unexpected_exception("checkpoint round trip");
  }
  try {
    grindid::estimation::EstimatorConfig config;
    config.algorithm = checkpoint.state.algorithm;
    grindid::estimation::make_estimator(config)->restore_state(checkpoint.state);
  } catch (const grindid::estimation::StateMismatch&) {
  } catch (const std::invalid_argument&) {
  } catch (...) {
    grindid::fuzz::unexpected_exception("restore_state");
  }
  return 0;
}
