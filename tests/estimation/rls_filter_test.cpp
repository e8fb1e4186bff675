// The RLS engine's safeguards: the wind-up guard (forgetting never lifts trace(P) above
// max_trace, and pauses when P starts above it) and the repair of a covariance that is not
// positive definite or not finite.
#include "grindid/estimation/rls_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace grindid::estimation {
namespace {

using Rls = ForgettingRls<2>;
const RobustUpdate kPlain{0.0, 0.0};  // no gate, no Huber weight

// n samples without excitation (phi = 0): only the forgetting acts on P.
void idle(Rls& rls, int n) {
  ChangeDetector off(0);
  for (int k = 0; k < n; ++k) rls.update(Rls::Vector::Zero(), 0.0, 1.0, kPlain, off);
}

TEST(RlsWindUp, UniformForgettingStopsAtTheTraceBound) {
  Rls rls(Rls::Vector(1.0, 1.0), Rls::Matrix::Identity() * 0.1, Rls::Vector(0.9, 0.9),
          ForgettingMode::kUniform, 10.0);
  idle(rls, 1000);  // unbounded, 0.2 / 0.9^1000 would overflow
  EXPECT_LE(rls.covariance().trace(), 10.0 * (1.0 + 1e-12));
  EXPECT_GT(rls.covariance().trace(), 9.0);
  // The shape of P is kept: uniform forgetting scales it.
  EXPECT_NEAR(rls.covariance()(0, 0), rls.covariance()(1, 1), 1e-12);
}

TEST(RlsWindUp, PerParameterForgettingStopsAtTheBoundAndKeepsAParameterWithoutForgetting) {
  Rls rls(Rls::Vector(1.0, 1.0), Rls::Matrix::Identity() * 0.1, Rls::Vector(0.9, 1.0),
          ForgettingMode::kPerParameter, 10.0);
  idle(rls, 1000);
  EXPECT_LE(rls.covariance().trace(), 10.0 * (1.0 + 1e-12));
  EXPECT_GT(rls.covariance()(0, 0), 9.0);
  EXPECT_DOUBLE_EQ(rls.covariance()(1, 1), 0.1);
}

TEST(RlsWindUp, ForgettingPausesWhenTheInitialCovarianceIsAboveTheBound) {
  for (const auto mode : {ForgettingMode::kUniform, ForgettingMode::kPerParameter}) {
    Rls rls(Rls::Vector(1.0, 1.0), Rls::Matrix::Identity() * 50.0, Rls::Vector(0.9, 0.9), mode,
            10.0);
    idle(rls, 100);
    EXPECT_DOUBLE_EQ(rls.covariance().trace(), 100.0);
  }
}

TEST(RlsRepair, ANonPositiveDefiniteCovarianceIsRepairedBeforeTheUpdate) {
  Rls rls(Rls::Vector(1.0, 1.0), Rls::Matrix::Identity(), Rls::Vector(1.0, 1.0),
          ForgettingMode::kUniform, 10.0);
  Rls::Matrix broken;
  broken << 1.0, 2.0, 2.0, 1.0;  // eigenvalues -1 and 3
  rls.set_covariance(broken);
  ChangeDetector off(0);
  const RlsStep step = rls.update(Rls::Vector(1.0, 0.5), 1.6, 0.01, kPlain, off);
  EXPECT_TRUE(step.repaired);
  EXPECT_TRUE(step.fused);
  Eigen::SelfAdjointEigenSolver<Rls::Matrix> eigen(rls.covariance());
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  // The next update finds P positive definite and repairs nothing.
  EXPECT_FALSE(rls.update(Rls::Vector(0.5, 1.0), 1.6, 0.01, kPlain, off).repaired);
}

TEST(RlsRepair, ANonFiniteCovarianceIsRepairedNotPropagated) {
  Rls rls(Rls::Vector(1.0, 1.0), Rls::Matrix::Identity(), Rls::Vector(1.0, 1.0),
          ForgettingMode::kUniform, 10.0);
  rls.set_covariance(Rls::Matrix::Constant(std::nan("")));
  ChangeDetector off(0);
  const RlsStep step = rls.update(Rls::Vector(1.0, 0.5), 1.6, 0.01, kPlain, off);
  EXPECT_TRUE(step.repaired);
  EXPECT_TRUE(rls.covariance().allFinite());
  EXPECT_TRUE(rls.parameters().allFinite());
}

}  // namespace
}  // namespace grindid::estimation
