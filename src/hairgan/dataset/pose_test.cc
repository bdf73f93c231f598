// ApplyPose (core/pose.h) on hair and on voxelised volumes, with the dataset's test hair and
// voxeliser.
#include "hairgan/core/pose.h"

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
