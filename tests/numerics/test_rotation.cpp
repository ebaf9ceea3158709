// Tests of core/numerics/rotation: closest_rotation against matrices built from a known polar
// decomposition, and the warm-started Newton fits against closest_rotation.
#include "core/numerics/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace sk {
namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Symmetric positive definite with eigenvalues in [0.5, 3]: M = R S has polar rotation R.
Eigen::Matrix3d random_stretch(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.5, 3.0);
  const Eigen::Matrix3d Q = random_rotation(rng);
  return Q * Eigen::Vector3d(u(rng), u(rng), u(rng)).asDiagonal() * Q.transpose();
}

TEST(Rotation, RecoversThePolarFactorOfRotationTimesStretch) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Matrix3d found = closest_rotation(R * random_stretch(rng));
    EXPECT_LT((found - R).norm(), 1e-10) << "trial " << trial;
    EXPECT_NEAR(found.determinant(), 1.0, 1e-12);
  }
}

TEST(Rotation, KabschAlignsRotatedPointSets) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Matrix3d R = random_rotation(rng);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d a(n(rng), n(rng), n(rng));
    M += (R * a) * a.transpose();  // Σ b aᵀ with b = R a
  }
  EXPECT_LT((closest_rotation(M) - R).norm(), 1e-10);
}

TEST(Rotation, NeverAReflectionAndIdentityForZero) {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const Eigen::Matrix3d found = closest_rotation(mirror);
  EXPECT_NEAR(found.determinant(), 1.0, 1e-12);
  EXPECT_LT((found * found.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_EQ(closest_rotation(Eigen::Matrix3d::Zero()), Eigen::Matrix3d::Identity());
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(closest_rotation(bad), Eigen::Matrix3d::Identity());
}

TEST(Rotation, NewtonStepsConvergeToClosestRotationFromAWarmStart) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d M = random_rotation(rng) * random_stretch(rng);
    const Eigen::Matrix3d exact = closest_rotation(M);
    // Start 0.3 rad away from the answer, well inside the basin.
    const Eigen::Matrix3d offset =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Eigen::Quaterniond q(offset * exact);
    const int steps = refine_rotation(M, q, 30);
    EXPECT_LE(steps, 30);
    EXPECT_LT((q.toRotationMatrix() - exact).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(Rotation, NewtonStepAtTheAnswerDoesNotMove) {
  std::mt19937 rng(5);
  const Eigen::Matrix3d M = random_rotation(rng) * random_stretch(rng);
  Eigen::Matrix3d R = closest_rotation(M);
  const Eigen::Matrix3d before = R;
  const double turn = rotation_newton_step(M, R);
  EXPECT_GE(turn, 0.0);
  EXPECT_LT(turn, 1e-12);
  EXPECT_LT((R - before).norm(), 1e-12);
}

TEST(Rotation, NewtonStepRefusesNonFiniteInput) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  EXPECT_LT(rotation_newton_step(M, R), 0.0);
  EXPECT_EQ(R, Eigen::Matrix3d::Identity());
}

}  // namespace
}  // namespace sk
