// Keeping a covariance matrix a covariance: symmetric and positive definite.
// Fixed-size Eigen types only, so nothing here allocates.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace grindid::estimation {

template <int N>
using SquareMatrix = Eigen::Matrix<double, N, N>;

template <int N>
void symmetrize(SquareMatrix<N>& P) {
  P = (0.5 * (P + P.transpose())).eval();
}

// Nearest symmetric positive-definite matrix in the Frobenius sense (Higham): symmetrize, then
// lift eigenvalues to a floor relative to the largest one. A matrix with NaN/Inf entries carries
// no usable information and is replaced by the fallback (the initial covariance).
template <int N>
void repair_covariance(SquareMatrix<N>& P, const SquareMatrix<N>& fallback) {
  if (!P.allFinite()) {
    P = fallback;
    return;
  }
  symmetrize<N>(P);
  Eigen::SelfAdjointEigenSolver<SquareMatrix<N>> eigen(P);
  if (eigen.info() != Eigen::Success) {
    P = fallback;
    return;
  }
  Eigen::Matrix<double, N, 1> values = eigen.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  // 1e-9 relative keeps the condition number below 1e9, far inside what the Cholesky factor and
  // the Kalman update resolve in double precision.
  const double floor = std::max(1.0e-9 * largest, 1.0e-300);
  for (int i = 0; i < N; ++i) values(i) = std::max(values(i), floor);
  P = eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
  symmetrize<N>(P);
}

// Lower Cholesky factor of P. Returns true when P had to be repaired first (not PD, not finite).
// P is symmetrized in place either way.
template <int N>
bool cholesky_or_repair(SquareMatrix<N>& P, const SquareMatrix<N>& fallback,
                        SquareMatrix<N>& lower) {
  symmetrize<N>(P);
  Eigen::LLT<SquareMatrix<N>> llt(P);
  if (llt.info() == Eigen::Success && P.allFinite()) {
    lower = llt.matrixL();
    if (lower.diagonal().minCoeff() > 0.0) return false;
  }
  repair_covariance<N>(P, fallback);
  llt.compute(P);
  // The eigenvalue floor makes P PD in exact arithmetic; if rounding still defeats the factor,
  // add growing jitter, and as the last resort fall back to the initial covariance.
  double jitter = 1.0e-12 * std::max(P.diagonal().maxCoeff(), 1.0e-300);
  for (int attempt = 0; attempt < 8 && llt.info() != Eigen::Success; ++attempt) {
    P.diagonal().array() += jitter;
    jitter *= 100.0;
    llt.compute(P);
  }
  if (llt.info() != Eigen::Success) {
    P = fallback;
    llt.compute(P);
  }
  lower = llt.matrixL();
  return true;
}

// PD test without keeping the factor (for the RLS filters, which do not need one). Small
// matrices use Sylvester's criterion (leading principal minors > 0): a few flops instead of a
// factorisation, which matters in a 30 ns update.
template <int N>
bool is_positive_definite(const SquareMatrix<N>& P) {
  // NaN fails every comparison below; Inf is caught by the finiteness test.
  if constexpr (N == 2) {
    return P(0, 1) == P(1, 0) && P(0, 0) > 0.0 && P(0, 0) * P(1, 1) - P(0, 1) * P(0, 1) > 0.0 &&
           std::isfinite(P(0, 0) + P(1, 1));
  } else if constexpr (N == 3) {
    return P(0, 1) == P(1, 0) && P(0, 2) == P(2, 0) && P(1, 2) == P(2, 1) && P(0, 0) > 0.0 &&
           P(0, 0) * P(1, 1) - P(0, 1) * P(0, 1) > 0.0 && P.determinant() > 0.0 &&
           std::isfinite(P(0, 0) + P(1, 1) + P(2, 2));
  } else {
    if (!P.allFinite() || P != P.transpose()) return false;
    Eigen::LLT<SquareMatrix<N>> llt(P);
    return llt.info() == Eigen::Success;
  }
}

}  // namespace grindid::estimation
