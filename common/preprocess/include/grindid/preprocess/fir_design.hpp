// Design of the linear-phase FIR kernels the preprocessing uses. A kernel is a vector of
// 2*half_width + 1 taps centred on its middle tap: applied at sample i it reads samples
// i - half_width .. i + half_width, so it has no phase of its own beyond that fixed look-ahead.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

namespace grindid::preprocess {

using Kernel = std::vector<double>;

// Blackman-windowed sinc low-pass, cutoff as a fraction of the sample rate, unit DC gain.
// Flat (< 0.1 %) below about cutoff - 2.75 / (2 half_width + 1) * rate, -74 dB above
// cutoff + the same.
Kernel blackman_lowpass(std::size_t half_width, double cutoff_fraction);
// Half-width for a Blackman low-pass whose transition band is `transition_fraction` wide.
std::size_t blackman_half_width(double transition_fraction);

// A windowed-sinc (Blackman) kernel that reads `advance` samples ahead (|advance| <=
// half_width): its output at i is the band-limited value at i + advance. [1] for advance 0.
Kernel fractional_advance(double advance, std::size_t half_width);

// The identity kernel [0 ... 0 1 0 ... 0].
Kernel identity_kernel(std::size_t half_width);

// 7-point central difference (6th order), in units of 1/sample.
Kernel central_difference7();

// Full convolution of two centred kernels (half-widths add).
Kernel convolve(const Kernel& a, const Kernel& b);
// a - b, both centred (the shorter one is padded).
Kernel subtract(const Kernel& a, const Kernel& b);
// Pads a centred kernel with zeros to half_width.
Kernel widen(const Kernel& k, std::size_t half_width);
std::size_t half_width_of(const Kernel& k);

// Frequency response at `fraction` of the sample rate, relative to the kernel's centre (so a
// symmetric kernel has a real response).
std::complex<double> response(const Kernel& k, double fraction);

// Least-squares fit of a centred kernel of half-width m to a desired response on
// [0, max_fraction] of the sample rate. symmetric: even kernel, desired must be real;
// else odd kernel, desired = j * imag part (real function given as the imaginary part).
Kernel least_squares_kernel(std::size_t m, double max_fraction, bool symmetric,
                            double (*desired)(double omega));

}  // namespace grindid::preprocess
