// Tests of the bust-dependent functions (BustMask, VoxelizeStrands with a bust, PoseBust).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hairgan/bust/bust.h"
#include "hairgan/bust/pose_bust.h"
#include "hairgan/dataset/test_hair.h"
#include "hairgan/dataset/voxelize.h"

namespace hairgan {
namespace {

const Bust& ProceduralBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

TEST(VoxelizeBustTest, BustMaskMatchesPointwiseSignedDistance) {
  for (const char* name : {"tiny", "cpu"}) {
    const VoxelGrid grid(GetPreset(name));
    const VoxelMask mask = BustMask(ProceduralBust(), grid);
    int64_t mismatches = 0;
    for (int d = 0; d < grid.depth(); ++d) {
      for (int h = 0; h < grid.height(); ++h) {
        for (int w = 0; w < grid.width(); ++w) {
          const bool inside = ProceduralBust().SignedDistance(grid.VoxelCenter(d, h, w)) < 0;
          mismatches += mask.at(d, h, w) != inside;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << name;
    // The head, neck and shoulders fill a few per cent of the box.
    const double fraction = double(mask.Count()) / mask.VoxelCount();
    EXPECT_GT(fraction, 0.02) << name;
    EXPECT_LT(fraction, 0.2) << name;
  }
}

TEST(VoxelizeBustTest, StrandsThroughTheHeadLeaveTheBustEmpty) {
  const VoxelGrid grid(GetPreset("cpu"));
  const Bust& bust = ProceduralBust();
  // Straight strands right through the head, front to back and side to side.
  HairModel hair;
  hair.strands.push_back(testing::StraightStrand({0.0, 1.72, 0.25}, {0.0, 1.72, -0.25}, 80));
  hair.strands.push_back(testing::StraightStrand({-0.3, 1.75, 0.0}, {0.3, 1.75, 0.0}, 80));
  VoxelizeStats stats;
  const Volume v = VoxelizeStrands({}, hair, grid, &bust, &stats);
  const VoxelMask mask = BustMask(bust, grid);
  int64_t inside = 0, outside_near = 0;
  for (int d = 0; d < grid.depth(); ++d) {
    for (int h = 0; h < grid.height(); ++h) {
      for (int w = 0; w < grid.width(); ++w) {
        if (v.Occupied(d, h, w) && mask.at(d, h, w)) ++inside;
        const Eigen::Vector3d c = grid.VoxelCenter(d, h, w);
        const double dist =
            std::min(testing::PointSegmentDistance(c, {0.0, 1.72, 0.25}, {0.0, 1.72, -0.25}),
                     testing::PointSegmentDistance(c, {-0.3, 1.75, 0.0}, {0.3, 1.75, 0.0}));
        if (dist < 0.4 * grid.step() && !mask.at(d, h, w) && v.Occupied(d, h, w)) ++outside_near;
      }
    }
  }
  EXPECT_EQ(inside, 0);
  EXPECT_GT(stats.excluded, 1000);
  EXPECT_GT(outside_near, 10);  // the parts outside the head are hair
}

TEST(VoxelizeBustTest, PoseBustRotatesTheSurface) {
  Pose pose;
  pose.angle_x_deg = 10;
  pose.angle_y_deg = -25;
  pose.angle_z_deg = 15;
  pose.mirror = true;  // ignored for the symmetric procedural bust
  const Bust posed = PoseBust(pose, ProceduralBust());
  Rng rng(4);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p =
        ProceduralBust().HeadCenter() + 0.15 * rng.UnitVector() * rng.Uniform();
    EXPECT_NEAR(posed.SignedDistance(pose.Rotation() * p), ProceduralBust().SignedDistance(p),
                1e-6);
    // Symmetric bust: the mirrored point is inside exactly when the point is (the distance is
    // only a bound deep inside, so compare the side, away from the surface).
    const Eigen::Vector3d m(-p.x(), p.y(), p.z());
    const double sd = ProceduralBust().SignedDistance(p);
    if (std::abs(sd) > 0.002) {
      EXPECT_EQ(ProceduralBust().SignedDistance(m) < 0, sd < 0);
    }
  }
}

}  // namespace
}  // namespace hairgan
