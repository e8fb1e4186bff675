// Raw channels -> (x, x-dot, F, in contact) per sample, streaming.
//
// Stages, in order:
//   1. Alignment and decimation at the input rate: each channel through its own kernel, a
//      linear-phase anti-alias low-pass (only when decimating) combined with a windowed-sinc
//      advance by the channel's delay_s. Without delays and decimation every kernel is [1].
//   2. Motion at the output rate, by MotionPath: penetration (x as is; x-dot measured or from
//      VelocityDifferentiator), displacement (filtered derivative), fusion / nominal depth
//      (ComplementaryFusion). The force goes through an identity kernel centred like the motion
//      kernels, so every channel leaves with the same fixed look-ahead: no relative skew.
//   3. Force tare (ForceTare) and contact detection (ContactDetector), per sample.
// The output is aligned with the input sample `index` (every decimation-th input sample) and
// carries its time. Kernels reach beyond the ends of the data: there the first/last value of
// x, displacement and force is repeated and the acceleration taken as 0, so the first and last
// look-ahead samples of a file are less accurate than the rest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>

#include "grindid/preprocess/preprocess_config.hpp"

namespace grindid::preprocess {

// One input sample; channels the configuration does not have are ignored.
struct RawSample {
  double time_s = 0.0;
  double penetration_m = std::numeric_limits<double>::quiet_NaN();
  double velocity_mps = std::numeric_limits<double>::quiet_NaN();
  double displacement_m = std::numeric_limits<double>::quiet_NaN();
  double acceleration_mps2 = std::numeric_limits<double>::quiet_NaN();
  double force_n = std::numeric_limits<double>::quiet_NaN();
  bool in_contact = false;  // used when channels.in_contact
};

struct ProcessedSample {
  std::uint64_t index = 0;  // 0-based index of the input sample this describes
  double time_s = 0.0;
  double penetration_m = std::numeric_limits<double>::quiet_NaN();  // NaN without motion input
  double velocity_mps = std::numeric_limits<double>::quiet_NaN();
  double force_n = std::numeric_limits<double>::quiet_NaN();  // tared; NaN without force input
  double force_offset_n = 0.0;                                // what the tare subtracted
  bool in_contact = false;
};

class Preprocessor {
 public:
  // Throws std::invalid_argument (validate()).
  explicit Preprocessor(PreprocessConfig config);
  ~Preprocessor();
  Preprocessor(Preprocessor&&) noexcept;
  Preprocessor& operator=(Preprocessor&&) noexcept;

  // Times must increase (the caller rejects rows whose time does not). Throws std::runtime_error
  // when the measured input rate does not fit output_rate_hz.
  void push(const RawSample& sample);
  // End of input: the samples held back for look-ahead are released by pop().
  void finish();
  std::optional<ProcessedSample> pop();

  MotionPath motion_path() const { return path_; }
  const PreprocessConfig& config() const { return config_; }
  // Known once the rate was measured (after the first 32 samples or at finish()).
  bool designed() const;
  double input_rate_hz() const;
  std::size_t decimation() const;
  // Fixed look-ahead from input to output, in input samples and in seconds (the latency a live
  // source adds); for kPenetration without velocity it includes the differentiator's.
  std::size_t look_ahead_input_samples() const;
  double look_ahead_s() const;

 private:
  struct Pipeline;
  PreprocessConfig config_;
  MotionPath path_;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace grindid::preprocess
