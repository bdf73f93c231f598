#include "hairgan/dataset/pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/dataset/test_hair.h"
#include "hairgan/dataset/voxelize.h"

namespace hairgan {
namespace {

using testing::AngleDeg;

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

TEST(PoseTest, ApplyPoseToHairMovesPointsAndKeepsOrder) {
  const HairModel hair = testing::ShellHairstyle({0, 1.65, 0}, 0.1, 0.12, 1.5, 20, 10, 3);
  Pose pose;
  pose.angle_x_deg = -10;
  pose.angle_y_deg = 20;
  pose.angle_z_deg = 15;
  pose.mirror = true;
  const HairModel moved = ApplyPose(pose, hair);
  ASSERT_EQ(moved.strands.size(), hair.strands.size());
  const Eigen::Isometry3d t = pose.Transform();
  for (size_t s = 0; s < hair.strands.size(); ++s) {
    ASSERT_EQ(moved.strands[s].size(), hair.strands[s].size());
    for (size_t i = 0; i < hair.strands[s].size(); ++i) {
      const Eigen::Vector3d expected = t * hair.strands[s][i].cast<double>();
      EXPECT_LT((moved.strands[s][i].cast<double>() - expected).norm(), 1e-6);
    }
    // Root stays first: the tangent maps by the linear part (root → tip preserved).
    const Eigen::Vector3d t0 = (hair.strands[s][1] - hair.strands[s][0]).cast<double>();
    const Eigen::Vector3d t1 = (moved.strands[s][1] - moved.strands[s][0]).cast<double>();
    EXPECT_LT(AngleDeg(pose.Linear() * t0, t1), 0.01);
  }
}

TEST(PoseTest, IdentityPoseLeavesVolumeUnchanged) {
  const VoxelGrid grid(GetPreset("tiny"));
  const HairModel hair = testing::ShellHairstyle({0, 1.62, 0}, 0.10, 0.14, 1.5, 500, 40, 2);
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid,
                                            VoxelMask(grid.depth(), grid.height(), grid.width()));
  const Volume u = ApplyPose(Pose{}, v);
  ASSERT_EQ(u.data.size(), v.data.size());
  for (size_t i = 0; i < v.data.size(); ++i) ASSERT_NEAR(u.data[i], v.data[i], 1e-5f) << i;
}

// Voxelising posed strands ≈ posing the voxelised volume.
TEST(PoseTest, VoxelizingRotatedStrandsMatchesRotatingTheVolume) {
  const VoxelGrid grid(GetPreset("cpu"));
  const testing::SyntheticHead head;
  const HairModel hair = testing::SyntheticHairstyle(head, 3000, 50, 9);
  const VoxelMask none(grid.depth(), grid.height(), grid.width());
  const Volume base = VoxelizeStrandsExcluding({}, hair, grid, none);
  Rng rng(77);
  PoseOptions always_mirror;
  always_mirror.mirror_probability = 1;
  std::vector<Pose> poses = {RandomPose(rng), RandomPose(rng), RandomPose(rng, always_mirror)};
  poses[0].angle_y_deg = 30;  // an extreme of the range
  poses[0].angle_x_deg = -15;
  for (const Pose& pose : poses) {
    const Volume direct = VoxelizeStrandsExcluding({}, ApplyPose(pose, hair), grid, none);
    const Volume rotated = ApplyPose(pose, base);
    const double iou = testing::OccupancyIoU(direct, rotated);
    double angle_sum = 0;
    int64_t both = 0;
    for (int d = 0; d < grid.depth(); ++d) {
      for (int h = 0; h < grid.height(); ++h) {
        for (int w = 0; w < grid.width(); ++w) {
          if (!direct.Occupied(d, h, w) || !rotated.Occupied(d, h, w)) continue;
          angle_sum += AngleDeg(direct.Vector(d, h, w).cast<double>(),
                                rotated.Vector(d, h, w).cast<double>());
          ++both;
        }
      }
    }
    std::printf(
        "pose (%.1f, %.1f, %.1f, mirror %d): IoU %.3f, mean direction difference %.2f deg\n",
        pose.angle_x_deg, pose.angle_y_deg, pose.angle_z_deg, pose.mirror, iou, angle_sum / both);
    EXPECT_GT(iou, 0.9);
    EXPECT_LT(angle_sum / both, 15.0);
  }
}

}  // namespace
}  // namespace hairgan
