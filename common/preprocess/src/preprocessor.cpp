#include "grindid/preprocess/preprocessor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "grindid/preprocess/centered_fir_bank.hpp"
#include "grindid/preprocess/complementary_fusion.hpp"
#include "grindid/preprocess/contact_detector.hpp"
#include "grindid/preprocess/force_tare.hpp"
#include "grindid/preprocess/velocity_differentiator.hpp"

namespace grindid::preprocess {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kRateProbe = 32;
// Extra half-width of a fractional-advance kernel beyond the advance itself.
constexpr std::size_t kAdvanceHalfWidth = 24;
// Anti-alias low-pass when decimating, as fractions of the output rate: flat to 0.3, -74 dB
// from 0.5 (the output Nyquist) on.
constexpr double kAntiAliasCutoff = 0.4;
constexpr double kAntiAliasTransition = 0.2;
// Kernel lengths, delays in samples and the decimation factor all grow with the input rate, so
// a rate far beyond any sensor (time steps of a microsecond or less: usually a wrong time scale)
// would ask for sizes beyond memory and integers; it is an input error instead.
constexpr double kMaxInputRateHz = 1.0e6;
// The same for the sizes a configuration can ask for at a plausible rate.
constexpr double kMaxSamples = 1.0e6;
// Longest delay the penetration-path differentiator keeps (VelocityDifferentiator's limit).

enum Channel { kPen, kVel, kDisp, kAcc, kForce, kChannels };

// Stage 2: from aligned channels at the output rate to (x, x-dot, F), all delayed alike.
struct MotionOut {
  std::uint64_t index;  // output-rate index
  double x, xdot, f;
};

class MotionStage {
 public:
  virtual ~MotionStage() = default;
  virtual void push(double time_s, const std::vector<double>& channels) = 0;
  virtual void finish() = 0;
  virtual std::optional<MotionOut> pop() = 0;
  virtual std::size_t look_ahead() const = 0;  // in output samples
};

// x, F as they are; x-dot from VelocityDifferentiator (today's penetration-only files).
class DifferentiatedPenetration : public MotionStage {
 public:
  DifferentiatedPenetration(double cutoff_hz, double rate_hz)
      : differentiator_(cutoff_hz),
        look_ahead_(3 + VelocityDifferentiator::filter_half_width_for(cutoff_hz, rate_hz)) {}
  void push(double time_s, const std::vector<double>& c) override {
    differentiator_.push(time_s, c[kPen]);
    held_.push_back({pushed_++, c[kPen], kNaN, c[kForce]});
  }
  void finish() override { differentiator_.finish(); }
  std::optional<MotionOut> pop() override {
    const auto v = differentiator_.pop();
    if (!v) return std::nullopt;
    MotionOut out = held_.front();
    held_.pop_front();
    out.xdot = *v;
    return out;
  }
  // Known from the rate before the differentiator has seen enough samples to design itself.
  std::size_t look_ahead() const override { return look_ahead_; }

 private:
  VelocityDifferentiator differentiator_;
  std::size_t look_ahead_;
  std::deque<MotionOut> held_;
  std::uint64_t pushed_ = 0;
};

// Every other path: one bank of centred kernels on the aligned channels.
class KernelMotion : public MotionStage {
 public:
  KernelMotion(std::vector<CenteredFirBank::Output> outputs, std::vector<int> output_of,
               double x_offset)
      : bank_(edges(), std::move(outputs)), output_of_(std::move(output_of)), x_offset_(x_offset) {}
  void push(double, const std::vector<double>& c) override { bank_.push(c); }
  void finish() override { bank_.finish(); }
  std::optional<MotionOut> pop() override {
    auto got = bank_.pop();
    if (!got) return std::nullopt;
    const auto pick = [&](int role) {
      const int o = output_of_[static_cast<std::size_t>(role)];
      return o < 0 ? kNaN : got->second[static_cast<std::size_t>(o)];
    };
    return MotionOut{got->first, pick(0) + x_offset_, pick(1), pick(2)};
  }
  std::size_t look_ahead() const override { return bank_.half_width(); }

 private:
  static std::vector<CenteredFirBank::Edge> edges() {
    std::vector<CenteredFirBank::Edge> e(kChannels, CenteredFirBank::Edge::kRepeat);
    e[kAcc] = CenteredFirBank::Edge::kZero;  // an AC-coupled sensor's mean
    return e;
  }
  CenteredFirBank bank_;
  std::vector<int> output_of_;  // x, x-dot, F -> bank output, -1 when absent
  double x_offset_;
};

double channel_value(const RawSample& s, int c) {
  switch (c) {
    case kPen:
      return s.penetration_m;
    case kVel:
      return s.velocity_mps;
    case kDisp:
      return s.displacement_m;
    case kAcc:
      return s.acceleration_mps2;
    default:
      return s.force_n;
  }
}

}  // namespace

struct Preprocessor::Pipeline {
  struct Meta {
    double time_s;
    bool in_contact;
  };

  PreprocessConfig config;
  MotionPath path;
  std::vector<bool> present = std::vector<bool>(kChannels, false);
  std::vector<RawSample> probe;
  bool designed = false;
  bool finished = false;
  double rate_hz = 0.0;
  std::size_t decimation = 1;
  std::unique_ptr<CenteredFirBank> align;
  std::unique_ptr<MotionStage> motion;
  std::unique_ptr<ForceTare> tare;
  ContactDetector contact;
  std::deque<Meta> meta;  // per input sample from meta_base
  std::uint64_t meta_base = 0;
  std::uint64_t pushed = 0;
  std::deque<ProcessedSample> out;

  Pipeline(const PreprocessConfig& c, MotionPath p) : config(c), path(p), contact(c.contact) {
    present[kPen] = c.channels.penetration;
    present[kVel] = c.channels.velocity;
    present[kDisp] = c.channels.displacement;
    present[kAcc] = c.channels.acceleration;
    present[kForce] = c.channels.force;
  }

  double delay_of(int channel) const {
    switch (channel) {
      case kPen:
        return config.delays.penetration_s;
      case kVel:
        return config.delays.velocity_s;
      case kDisp:
        return config.delays.displacement_s;
      case kAcc:
        return config.delays.acceleration_s;
      default:
        return config.delays.force_s;
    }
  }

  // Kernels that do not fit the measured rate (a crossover above a tenth of it, ...) are a
  // property of the data, not of the program: std::runtime_error like a rate mismatch.
  void design() {
    try {
      design_for_measured_rate();
    } catch (const std::invalid_argument& error) {
      throw std::runtime_error(error.what());
    }
  }

  void design_for_measured_rate() {
    designed = true;
    if (probe.size() >= 2) {
      rate_hz =
          static_cast<double>(probe.size() - 1) / (probe.back().time_s - probe.front().time_s);
      if (!(rate_hz <= kMaxInputRateHz)) {
        throw std::runtime_error("input rate " + std::to_string(rate_hz) + " Hz is above the " +
                                 std::to_string(kMaxInputRateHz) +
                                 " Hz the preprocessing supports (is the time column's scale "
                                 "right?)");
      }
    }
    const bool needs_rate = path == MotionPath::kDisplacement || path == MotionPath::kFusion ||
                            path == MotionPath::kAccelerationNominal;
    if (needs_rate && !(rate_hz > 0.0)) {
      throw std::runtime_error(std::string("the ") + motion_path_name(path) +
                               " motion path needs at least 2 samples to measure the input rate");
    }
    if (config.output_rate_hz > 0.0 && rate_hz > 0.0) {
      const double ratio = rate_hz / config.output_rate_hz;
      const double rounded = std::round(ratio);
      if (rounded > kMaxSamples) {
        throw std::runtime_error("output_rate_hz " + std::to_string(config.output_rate_hz) +
                                 " is too far below the input rate " + std::to_string(rate_hz) +
                                 " Hz");
      }
      if (rounded < 1.0 || std::abs(ratio - rounded) > 0.01 * rounded) {
        throw std::runtime_error("input rate " + std::to_string(rate_hz) +
                                 " Hz is not an integer multiple of output_rate_hz " +
                                 std::to_string(config.output_rate_hz));
      }
      decimation = static_cast<std::size_t>(rounded);
    }
    const double output_rate = rate_hz > 0.0 ? rate_hz / static_cast<double>(decimation) : 0.0;

    // Stage 1: anti-alias (when decimating) and delay compensation, per channel.
    Kernel anti_alias{1.0};
    if (decimation > 1) {
      const double d = static_cast<double>(decimation);
      anti_alias =
          blackman_lowpass(blackman_half_width(kAntiAliasTransition / d), kAntiAliasCutoff / d);
    }
    std::vector<CenteredFirBank::Output> aligned(kChannels);
    for (int c = 0; c < kChannels; ++c) {
      if (!present[static_cast<std::size_t>(c)]) continue;
      Kernel k = anti_alias;
      const double advance = delay_of(c) * rate_hz;
      if (advance > kMaxSamples) {
        throw std::runtime_error("a delay_s of " + std::to_string(delay_of(c)) + " s is " +
                                 std::to_string(advance) + " samples at " +
                                 std::to_string(rate_hz) + " Hz, more than the alignment supports");
      }
      if (advance != 0.0) {
        const auto m = static_cast<std::size_t>(std::ceil(advance)) + kAdvanceHalfWidth;
        k = convolve(k, fractional_advance(advance, m));
      }
      aligned[static_cast<std::size_t>(c)] = {{static_cast<std::size_t>(c), k}};
    }
    for (auto& o : aligned) {
      if (o.empty()) o = {{0, Kernel{0.0}}};  // absent channel: a placeholder 0
    }
    std::vector<CenteredFirBank::Edge> edges(kChannels, CenteredFirBank::Edge::kRepeat);
    edges[kAcc] = CenteredFirBank::Edge::kZero;
    align = std::make_unique<CenteredFirBank>(edges, aligned, decimation);

    // Stage 2: motion.
    if (path == MotionPath::kPenetration && !config.channels.velocity) {
      motion = std::make_unique<DifferentiatedPenetration>(config.velocity_filter_cutoff_hz,
                                                           output_rate);
    } else {
      std::vector<CenteredFirBank::Output> outputs;
      std::vector<int> output_of(3, -1);
      const auto add = [&](int role, CenteredFirBank::Output o) {
        output_of[static_cast<std::size_t>(role)] = static_cast<int>(outputs.size());
        outputs.push_back(std::move(o));
      };
      double x_offset = 0.0;
      switch (path) {
        case MotionPath::kPenetration:
          add(0, {{kPen, {1.0}}});
          add(1, {{kVel, {1.0}}});
          break;
        case MotionPath::kDisplacement: {
          const double fraction = 0.5 * config.velocity_filter_cutoff_hz / output_rate;
          Kernel rate = central_difference7();
          if (config.velocity_filter_cutoff_hz < 0.4 * output_rate) {
            rate = convolve(rate, blackman_lowpass(blackman_half_width(fraction),
                                                   config.velocity_filter_cutoff_hz / output_rate));
          }
          for (double& c : rate) c *= output_rate;
          add(0, {{kDisp, {1.0}}});
          add(1, {{kDisp, rate}});
          break;
        }
        case MotionPath::kFusion:
        case MotionPath::kAccelerationNominal: {
          const ComplementaryFusion f =
              design_complementary_fusion(output_rate, config.crossover_hz);
          if (path == MotionPath::kFusion) {
            add(0, {{kDisp, f.low}, {kAcc, f.high}});
            add(1, {{kDisp, f.low_rate}, {kAcc, f.high_rate}});
          } else {
            add(0, {{kAcc, f.high}});
            add(1, {{kAcc, f.high_rate}});
            x_offset = config.nominal_depth_m;
          }
          break;
        }
        case MotionPath::kNone:
          break;
      }
      if (present[kForce]) add(2, {{kForce, {1.0}}});
      if (outputs.empty()) add(2, {{kForce, {0.0}}});
      motion = std::make_unique<KernelMotion>(std::move(outputs), std::move(output_of), x_offset);
    }
    tare = std::make_unique<ForceTare>(config.force_offset, config.tare_memory_s,
                                       output_rate > 0.0 ? output_rate : 1.0);
    for (const RawSample& s : probe) feed(s);
    probe.clear();
  }

  void feed(const RawSample& s) {
    std::vector<double> values(kChannels, 0.0);
    for (int c = 0; c < kChannels; ++c) {
      if (present[static_cast<std::size_t>(c)])
        values[static_cast<std::size_t>(c)] = channel_value(s, c);
    }
    align->push(values);
    drain();
  }

  void drain() {
    while (auto a = align->pop()) {
      motion->push(meta_at(a->first).time_s, a->second);
    }
    while (auto m = motion->pop()) emit(*m);
  }

  const Meta& meta_at(std::uint64_t input_index) const {
    return meta[static_cast<std::size_t>(input_index - meta_base)];
  }

  void emit(const MotionOut& m) {
    const std::uint64_t index = m.index * decimation;
    const Meta info = meta_at(index);
    ProcessedSample s;
    s.index = index;
    s.time_s = info.time_s;
    s.penetration_m = path == MotionPath::kNone ? kNaN : m.x;
    s.velocity_mps = path == MotionPath::kNone ? kNaN : m.xdot;
    const bool has_force = config.channels.force;
    // auto: the first sample not known (from x) to be in contact seeds the tare. Without a
    // seed an offset above contact_min_force_n would look like a contact from the start, and
    // samples in contact are never used to tare: the offset would never be learnt.
    if (has_force && tare->tracking() && tare->observations() == 0 &&
        !(s.penetration_m > config.contact.min_penetration_m)) {
      tare->observe(s.time_s, m.f);
    }
    s.force_offset_n = has_force ? tare->offset(s.time_s) : 0.0;
    s.force_n = has_force ? m.f - s.force_offset_n : kNaN;
    if (config.channels.in_contact) {
      s.in_contact = info.in_contact;
    } else {
      s.in_contact = contact.update(s.time_s, s.penetration_m, s.force_n);
    }
    // Evidence that the tool is really off the part: a tared force below the contact threshold
    // and, with motion, x at or below the contact depth as well.
    const bool force_quiet = !(s.force_n > config.contact.min_force_n);
    const bool off_the_part =
        force_quiet &&
        (path == MotionPath::kNone || !(s.penetration_m > config.contact.min_penetration_m));
    if (has_force && tare->tracking() && !s.in_contact &&
        s.time_s - contact.last_change_s() >= config.tare_guard_s && off_the_part) {
      tare->observe(s.time_s, m.f);
    }
    out.push_back(s);
    // Metadata up to this sample is no longer needed.
    while (meta_base < index && !meta.empty()) {
      meta.pop_front();
      ++meta_base;
    }
  }
};

Preprocessor::Preprocessor(PreprocessConfig config)
    : config_(std::move(config)), path_(select_motion_path(config_)) {
  validate(config_);
  pipeline_ = std::make_unique<Pipeline>(config_, path_);
}

Preprocessor::~Preprocessor() = default;
Preprocessor::Preprocessor(Preprocessor&&) noexcept = default;
Preprocessor& Preprocessor::operator=(Preprocessor&&) noexcept = default;

void Preprocessor::push(const RawSample& sample) {
  Pipeline& p = *pipeline_;
  if (p.finished) throw std::logic_error("Preprocessor::push after finish");
  p.meta.push_back({sample.time_s, sample.in_contact});
  ++p.pushed;
  if (!p.designed) {
    p.probe.push_back(sample);
    if (p.probe.size() >= kRateProbe) p.design();
    return;
  }
  p.feed(sample);
}

void Preprocessor::finish() {
  Pipeline& p = *pipeline_;
  if (p.finished) return;
  p.finished = true;
  if (!p.designed) {
    if (p.probe.empty()) return;
    p.design();
  }
  p.align->finish();
  while (auto a = p.align->pop()) p.motion->push(p.meta_at(a->first).time_s, a->second);
  p.motion->finish();
  while (auto m = p.motion->pop()) p.emit(*m);
}

std::optional<ProcessedSample> Preprocessor::pop() {
  Pipeline& p = *pipeline_;
  if (p.out.empty()) return std::nullopt;
  ProcessedSample s = p.out.front();
  p.out.pop_front();
  return s;
}

bool Preprocessor::designed() const {
  return pipeline_->designed;
}
double Preprocessor::input_rate_hz() const {
  return pipeline_->rate_hz;
}
std::size_t Preprocessor::decimation() const {
  return pipeline_->decimation;
}
std::size_t Preprocessor::look_ahead_input_samples() const {
  const Pipeline& p = *pipeline_;
  if (!p.designed) return 0;
  return p.align->half_width() + p.decimation * p.motion->look_ahead();
}
double Preprocessor::look_ahead_s() const {
  const Pipeline& p = *pipeline_;
  return p.rate_hz > 0.0 ? static_cast<double>(look_ahead_input_samples()) / p.rate_hz : 0.0;
}

}  // namespace grindid::preprocess
