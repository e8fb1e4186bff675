#include "grindid/preprocess/centered_fir_bank.hpp"

#include <algorithm>
#include <stdexcept>

namespace grindid::preprocess {

CenteredFirBank::CenteredFirBank(std::vector<Edge> channel_edges, std::vector<Output> outputs,
                                 std::size_t step)
    : edges_(std::move(channel_edges)), outputs_(std::move(outputs)), step_(step) {
  if (step_ == 0) throw std::invalid_argument("CenteredFirBank: step must be >= 1");
  for (const Output& output : outputs_) {
    for (const Term& term : output) {
      if (term.channel >= edges_.size() || term.kernel.size() % 2 == 0) {
        throw std::invalid_argument("CenteredFirBank: bad term");
      }
      half_width_ = std::max(half_width_, half_width_of(term.kernel));
    }
  }
  for (Output& output : outputs_) {
    for (Term& term : output) term.kernel = widen(term.kernel, half_width_);
  }
}

void CenteredFirBank::push(const std::vector<double>& values) {
  if (values.size() != edges_.size()) throw std::invalid_argument("CenteredFirBank: channels");
  if (pushed_ == 0) first_ = values;
  samples_.push_back(values);
  ++pushed_;
}

void CenteredFirBank::finish() {
  finished_ = true;
}

double CenteredFirBank::value(std::size_t channel, std::int64_t index) const {
  if (index < 0) return edges_[channel] == Edge::kZero ? 0.0 : first_[channel];
  if (static_cast<std::uint64_t>(index) >= pushed_) {
    return edges_[channel] == Edge::kZero ? 0.0 : samples_.back()[channel];
  }
  return samples_[static_cast<std::size_t>(static_cast<std::uint64_t>(index) - base_)][channel];
}

std::optional<std::pair<std::uint64_t, std::vector<double>>> CenteredFirBank::pop() {
  if (next_ >= pushed_) return std::nullopt;
  if (!finished_ && next_ + half_width_ >= pushed_) return std::nullopt;
  const auto centre = static_cast<std::int64_t>(next_);
  const auto w = static_cast<std::int64_t>(half_width_);
  std::vector<double> out(outputs_.size(), 0.0);
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    double sum = 0.0;
    for (const Term& term : outputs_[o]) {
      for (std::size_t j = 0; j < term.kernel.size(); ++j) {
        if (term.kernel[j] == 0.0) continue;
        sum += term.kernel[j] * value(term.channel, centre + static_cast<std::int64_t>(j) - w);
      }
    }
    out[o] = sum;
  }
  const std::uint64_t index = next_;
  next_ += step_;
  // Keep what the next computation reads (and the last sample, for the edge).
  const std::uint64_t keep_from = next_ > half_width_ ? next_ - half_width_ : 0;
  while (base_ < keep_from && samples_.size() > 1) {
    samples_.pop_front();
    ++base_;
  }
  return std::make_pair(index, std::move(out));
}

}  // namespace grindid::preprocess
