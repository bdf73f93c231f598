#include "hairgan/core/pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"

namespace hairgan {
namespace {

TEST(PoseTest, TransformIsRotationAboutBoxCentreAfterMirror) {
  Pose pose;
  pose.angle_x_deg = 12;
  pose.angle_y_deg = -25;
  pose.angle_z_deg = 7;
  const Eigen::Matrix3d r = pose.RotationMatrix();
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  const Eigen::Vector3d c = ModelBox::Center();
  EXPECT_LT((pose.Transform() * c - c).norm(), 1e-12);
  EXPECT_LT((pose.Rotation() * c - c).norm(), 1e-12);
  // X first, then Y, then Z, each a right-handed rotation about the model axis through C.
  const Eigen::Vector3d p(0.05, 1.7, -0.08);
  auto rotate = [](const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double deg) {
    return Eigen::AngleAxisd(deg * M_PI / 180, axis) * v;
  };
  Eigen::Vector3d q = p - c;
  q = rotate(q, Eigen::Vector3d::UnitX(), 12);
  q = rotate(q, Eigen::Vector3d::UnitY(), -25);
  q = rotate(q, Eigen::Vector3d::UnitZ(), 7);
  EXPECT_LT((pose.Transform() * p - (c + q)).norm(), 1e-12);
  // Right-handed about y: +z (the face direction) turns towards +x for a positive angle.
  Pose turn;
  turn.angle_y_deg = 90;
  EXPECT_LT((turn.RotationMatrix() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(),
            1e-12);
  // Mirror: x → −x about the plane x = 0 first, then the rotation.
  pose.mirror = true;
  EXPECT_NEAR(pose.Linear().determinant(), -1.0, 1e-12);
  const Eigen::Vector3d pm(-p.x(), p.y(), p.z());
  EXPECT_LT((pose.Transform() * p - pose.Rotation() * pm).norm(), 1e-12);
  EXPECT_LT((pose.Transform().inverse() * (pose.Transform() * p) - p).norm(), 1e-12);
  Pose mirror_only;
  mirror_only.mirror = true;
  EXPECT_LT((mirror_only.Transform() * p - pm).norm(), 1e-12);
}

TEST(PoseTest, RandomAnglesAreUniformWithinTheirRanges) {
  Rng rng(2024);
  const PoseOptions options;
  const int n = 20000;
  std::vector<double> ax, ay, az;
  int mirrored = 0;
  for (int i = 0; i < n; ++i) {
    const Pose p = RandomPose(rng, options);
    ax.push_back(p.angle_x_deg);
    ay.push_back(p.angle_y_deg);
    az.push_back(p.angle_z_deg);
    mirrored += p.mirror;
  }
  // Kolmogorov–Smirnov distance to U[−max, max]; 1.95/√n is the 0.1 % critical value.
  auto ks = [&](std::vector<double> v, double max) {
    std::sort(v.begin(), v.end());
    EXPECT_GE(v.front(), -max);
    EXPECT_LT(v.back(), max);
    EXPECT_LT(v.front(), -0.99 * max);  // the whole range is used
    EXPECT_GT(v.back(), 0.99 * max);
    double worst = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      const double cdf = (v[i] + max) / (2 * max);
      worst = std::max({worst, std::abs(cdf - double(i) / n), std::abs(cdf - double(i + 1) / n)});
    }
    return worst;
  };
  const double crit = 1.95 / std::sqrt(double(n));
  EXPECT_LT(ks(ax, 15), crit);
  EXPECT_LT(ks(ay, 30), crit);
  EXPECT_LT(ks(az, 20), crit);
  // Mirror with probability 0.5: within 4 standard deviations (σ = √(n/4)).
  EXPECT_NEAR(mirrored, n / 2, 4 * std::sqrt(n / 4.0));
  // Other options: no mirror, no x rotation.
  PoseOptions fixed;
  fixed.mirror_probability = 0;
  fixed.max_angle_x_deg = 0;
  for (int i = 0; i < 100; ++i) {
    const Pose p = RandomPose(rng, fixed);
    EXPECT_FALSE(p.mirror);
    EXPECT_EQ(p.angle_x_deg, 0.0);
  }
}

TEST(PoseTest, RandomPoseIsDeterministicAndDrawsFourNumbers) {
  Rng a(5), b(5), c(5);
  const Pose pa = RandomPose(a), pb = RandomPose(b);
  EXPECT_EQ(pa.angle_x_deg, pb.angle_x_deg);
  EXPECT_EQ(pa.angle_z_deg, pb.angle_z_deg);
  EXPECT_EQ(pa.mirror, pb.mirror);
  for (int i = 0; i < 4; ++i) c.Uniform();
  EXPECT_EQ(a.NextU64(), c.NextU64());
}

TEST(PoseTest, RejectsBadOptions) {
  Rng rng(1);
  PoseOptions bad;
  bad.max_angle_y_deg = -1;
  EXPECT_THROW(RandomPose(rng, bad), InvalidArgument);
  bad = {};
  bad.mirror_probability = 1.5;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  Volume two_channels(2, 12, 16, 16);
  EXPECT_THROW(ApplyPose(Pose{}, two_channels), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
