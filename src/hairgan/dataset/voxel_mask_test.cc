#include "hairgan/dataset/voxel_mask.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"

namespace hairgan {
namespace {

TEST(VoxelMaskTest, DistanceTransformMatchesBruteForce) {
  Rng rng(7);
  VoxelMask mask(9, 11, 13);
  for (auto& v : mask.data) v = rng.Bernoulli(0.03);
  mask.at(4, 5, 6) = 1;
  const std::vector<float> dist = SquaredDistanceTransform(mask);
  for (int d = 0; d < mask.depth; ++d) {
    for (int h = 0; h < mask.height; ++h) {
      for (int w = 0; w < mask.width; ++w) {
        double best = 1e30;
        for (int d2 = 0; d2 < mask.depth; ++d2) {
          for (int h2 = 0; h2 < mask.height; ++h2) {
            for (int w2 = 0; w2 < mask.width; ++w2) {
              if (!mask.at(d2, h2, w2)) continue;
              best = std::min<double>(
                  best, (d - d2) * (d - d2) + (h - h2) * (h - h2) + (w - w2) * (w - w2));
            }
          }
        }
        ASSERT_FLOAT_EQ(dist[mask.Index(d, h, w)], best) << d << " " << h << " " << w;
      }
    }
  }
}

TEST(VoxelMaskTest, DistanceTransformOfEmptyMaskIsInfinite) {
  const std::vector<float> dist = SquaredDistanceTransform(VoxelMask(3, 4, 5));
  for (float x : dist) EXPECT_TRUE(std::isinf(x));
}

TEST(VoxelMaskTest, ClosingFillsNarrowGapButNotWideOne) {
  // Two slabs 2 voxels apart (gap of 1 voxel) and two slabs 6 voxels apart (gap of 5).
  VoxelMask narrow(20, 20, 20), wide(20, 20, 20);
  for (int d = 0; d < 20; ++d) {
    for (int h = 0; h < 20; ++h) {
      for (int w = 3; w < 8; ++w) narrow.at(d, h, w) = wide.at(d, h, w) = 1;
      for (int w = 9; w < 14; ++w) narrow.at(d, h, w) = 1;
      for (int w = 13; w < 18; ++w) wide.at(d, h, w) = 1;
    }
  }
  const VoxelMask cn = CloseMask(narrow, 1.5);
  const VoxelMask cw = CloseMask(wide, 1.5);
  for (int d = 0; d < 20; ++d) {
    for (int h = 0; h < 20; ++h) {
      // On the 4 box edges parallel to w the gap stays open: the ball there reaches diagonally
      // outside the box, where there is no hair (the box boundary neither erodes nor adds hair).
      const bool edge = (d == 0 || d == 19) && (h == 0 || h == 19);
      EXPECT_EQ(cn.at(d, h, 8), edge ? 0 : 1) << "gap voxel at " << d << "," << h;
      for (int w = 8; w < 13; ++w) EXPECT_EQ(cw.at(d, h, w), 0);
    }
  }
  // The slabs touch the box boundary: closing must not erode or grow them there.
  EXPECT_EQ(cw.Count(), wide.Count());
  EXPECT_EQ(cn.Count(), narrow.Count() + 20 * 20 - 4);
}

TEST(VoxelMaskTest, ClosingKeepsABallAndFillsAHole) {
  VoxelMask ball(25, 25, 25);
  for (int d = 0; d < 25; ++d) {
    for (int h = 0; h < 25; ++h) {
      for (int w = 0; w < 25; ++w) {
        ball.at(d, h, w) = (d - 12) * (d - 12) + (h - 12) * (h - 12) + (w - 12) * (w - 12) <= 64;
      }
    }
  }
  EXPECT_EQ(CloseMask(ball, 2.5).Count(), ball.Count());  // convex: unchanged
  VoxelMask holed = ball;
  holed.at(12, 12, 12) = 0;  // an interior hole
  const VoxelMask closed = CloseMask(holed, 1.0);
  EXPECT_EQ(closed.at(12, 12, 12), 1);
  EXPECT_EQ(closed.Count(), ball.Count());
  EXPECT_EQ(CloseMask(holed, 0.0).Count(), holed.Count());
  // A box with a one-voxel pit in a face: a ball of radius 1 (6-neighbourhood) cannot fill it,
  // one of 1.5 (18-neighbourhood) can; the box itself is closed under both.
  VoxelMask box(20, 20, 20);
  for (int d = 5; d < 15; ++d) {
    for (int h = 5; h < 15; ++h) {
      for (int w = 5; w < 15; ++w) box.at(d, h, w) = 1;
    }
  }
  EXPECT_EQ(CloseMask(box, 1.5).Count(), box.Count());
  VoxelMask pitted = box;
  pitted.at(10, 10, 5) = 0;
  EXPECT_EQ(CloseMask(pitted, 1.0).at(10, 10, 5), 0);
  EXPECT_EQ(CloseMask(pitted, 1.5).at(10, 10, 5), 1);
  EXPECT_EQ(CloseMask(pitted, 1.5).Count(), box.Count());
}

TEST(VoxelMaskTest, FillCavitiesFillsHollowBoxAndRespectsWalls) {
  VoxelMask shell(10, 10, 10), walls(10, 10, 10);
  for (int d = 2; d <= 7; ++d) {
    for (int h = 2; h <= 7; ++h) {
      for (int w = 2; w <= 7; ++w) {
        const bool border = d == 2 || d == 7 || h == 2 || h == 7 || w == 2 || w == 7;
        shell.at(d, h, w) = border;
      }
    }
  }
  EXPECT_EQ(EnclosedVoxels(shell).Count(), 4 * 4 * 4);
  const VoxelMask filled = FillCavities(shell);
  EXPECT_EQ(filled.Count(), 6 * 6 * 6);
  // A wall block inside the shell is not filled.
  walls.at(4, 4, 4) = 1;
  walls.at(4, 4, 5) = 1;
  EXPECT_EQ(FillCavities(shell, &walls).Count(), 6 * 6 * 6 - 2);
  // A hole in the shell opens the inside to the outside: nothing is enclosed.
  VoxelMask open = shell;
  open.at(2, 5, 5) = 0;
  EXPECT_EQ(EnclosedVoxels(open).Count(), 0);
  VoxelMask mismatched(3, 3, 3);
  EXPECT_THROW(EnclosedVoxels(shell, &mismatched), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
