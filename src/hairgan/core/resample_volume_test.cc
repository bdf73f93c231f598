// ResampleVolume (resample_volume.h): both rules on a small volume whose answers are known.
#include "hairgan/core/resample_volume.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {
namespace {

// [3, 12, 16, 16] with a 4 × 4 × 4 block of `vector` at d, h, w ∈ [4, 8).
Volume BlockVolume(const Eigen::Vector3f& vector) {
  Volume v(3, 12, 16, 16);
  for (int d = 4; d < 8; ++d)
    for (int h = 4; h < 8; ++h)
      for (int w = 4; w < 8; ++w)
        for (int c = 0; c < 3; ++c) v.at(c, d, h, w) = vector[c];
  return v;
}

TEST(ResampleVolume, IdentityGivesTheInputBackUnderBothRules) {
  const Volume in = BlockVolume(Eigen::Vector3f(0, -0.7f, 0));
  const auto identity = [](const Eigen::Vector3d& p) {
    return ResampleSource{p, Eigen::Matrix3d::Identity()};
  };
  const Volume signed_length = ResampleVolume(in, ResampleRule::kSignedLength, identity);
  const Volume unit = ResampleVolume(in, ResampleRule::kUnitOccupancy, identity);
  for (size_t i = 0; i < in.data.size(); ++i) {
    EXPECT_NEAR(signed_length.data[i], in.data[i], 1e-6) << i;  // the length 0.7 is kept
    EXPECT_NEAR(unit.data[i], in.data[i] == 0 ? 0.f : in.data[i] / 0.7f, 1e-6) << i;  // unit
  }
}

TEST(ResampleVolume, OneVoxelShiftMovesTheBlockAndTheVectorMapTurnsIt) {
  const Volume in = BlockVolume(Eigen::Vector3f(0, -1, 0));
  const VoxelGrid grid(12, 16, 16);
  // Output p samples p − one voxel along +x: the block moves by +1 in w; the map turns (0, −1, 0)
  // into (1, 0, 0) (90° about z).
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  const auto shift = [&](const Eigen::Vector3d& p) {
    return ResampleSource{p - Eigen::Vector3d(grid.step(), 0, 0), turn};
  };
  for (const ResampleRule rule : {ResampleRule::kUnitOccupancy, ResampleRule::kSignedLength}) {
    const Volume out = ResampleVolume(in, rule, shift);
    int occupied = 0;
    for (int d = 0; d < 12; ++d)
      for (int h = 0; h < 16; ++h)
        for (int w = 0; w < 16; ++w) {
          const bool inside = d >= 4 && d < 8 && h >= 4 && h < 8 && w >= 5 && w < 9;
          EXPECT_EQ(out.Occupied(d, h, w), inside) << d << " " << h << " " << w;
          occupied += out.Occupied(d, h, w);
          if (inside) {
            EXPECT_NEAR(out.at(0, d, h, w), 1.0, 1e-5);
            EXPECT_NEAR(out.at(1, d, h, w), 0.0, 1e-5);
          }
        }
    EXPECT_EQ(occupied, 64);
  }
}

TEST(ResampleVolume, HalfVoxelOffsetDiffersByRule) {
  // Halfway between the block's last layer and the empty one: the unit rule's occupancy is ½ (kept,
  // unit length); the signed rule keeps half the length. Opposite signs cancel in neither: the
  // signed rule aligns them to the longest corner.
  Volume in = BlockVolume(Eigen::Vector3f(0, -1, 0));
  for (int d = 4; d < 8; ++d)
    for (int h = 4; h < 8; ++h) in.at(1, d, h, 5) = 1;  // column w = 5 points up
  const VoxelGrid grid(12, 16, 16);
  const auto half = [&](const Eigen::Vector3d& p) {
    return ResampleSource{p + Eigen::Vector3d(0.5 * grid.step(), 0, 0),
                          Eigen::Matrix3d::Identity()};
  };
  const Volume unit = ResampleVolume(in, ResampleRule::kUnitOccupancy, half);
  const Volume signed_length = ResampleVolume(in, ResampleRule::kSignedLength, half);
  // w = 7 samples between w = 7 (occupied) and w = 8 (empty).
  EXPECT_TRUE(unit.Occupied(5, 5, 7));
  EXPECT_NEAR(unit.Vector(5, 5, 7).norm(), 1.0, 1e-5);
  EXPECT_NEAR(signed_length.Vector(5, 5, 7).norm(), 0.5, 1e-5);
  // w = 4 samples between w = 4 (down) and w = 5 (up): the unit rule's mean cancels and falls back
  // to a corner's vector; the signed rule aligns the two and keeps the full length.
  EXPECT_NEAR(unit.Vector(5, 5, 4).norm(), 1.0, 1e-5);
  EXPECT_NEAR(std::abs(unit.at(1, 5, 5, 4)), 1.0, 1e-5);
  EXPECT_NEAR(signed_length.Vector(5, 5, 4).norm(), 1.0, 1e-5);
}

TEST(ResampleVolume, NeedsThreeChannels) {
  const Volume two(2, 12, 16, 16);
  const auto identity = [](const Eigen::Vector3d& p) {
    return ResampleSource{p, Eigen::Matrix3d::Identity()};
  };
  EXPECT_THROW(ResampleVolume(two, ResampleRule::kSignedLength, identity), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
