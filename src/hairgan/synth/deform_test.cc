#include "hairgan/synth/deform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A rough shape filling a slab in front of everything (every point visible).
RoughShape SlabShape() {
  const Preset& preset = GetPreset("cpu");
  const VoxelGrid grid(preset);
  Volume v(3, grid.depth(), grid.height(), grid.width());
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w)
        if (std::abs(grid.VoxelCenter(d, h, w).z() - 0.15) < 0.05) v.at(1, d, h, w) = -1;
  return BuildRoughShape({}, v);
}

// Uniform map: direction (sin a, −cos a) (a from straight down towards +x), confidence 1.
Maps UniformMap(int size, double a) {
  Maps maps(4, size, size);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      maps.at(0, v, u) = float((std::sin(a) + 1) / 2);
      maps.at(1, v, u) = float((-std::cos(a) + 1) / 2);
      maps.at(2, v, u) = 1;
    }
  return maps;
}

HairModel VerticalStrands() {
  HairModel hair;
  for (int s = 0; s < 3; ++s) {
    Strand strand;
    for (int i = 0; i < 50; ++i) strand.emplace_back(-0.05f + 0.05f * s, 1.85f - 0.004f * i, 0.19f);
    hair.strands.push_back(strand);
  }
  return hair;
}

TEST(Deform, StrandsTurnTowardsTheImageOrientationSmoothly) {
  const RoughShape shape = SlabShape();
  const Maps maps = UniformMap(256, 20 * kPi / 180);
  HairModel hair = VerticalStrands();
  const HairModel original = hair;
  DeformOptions options;
  options.max_displacement = 1.0;  // uncapped, to see the least-squares solution itself
  const DeformStats stats = DeformStrandsToImage(options, maps, shape, nullptr, &hair);
  EXPECT_EQ(stats.strands_deformed, 3);
  EXPECT_NEAR(stats.mean_angle_before, 20.0, 0.01);
  EXPECT_LT(stats.mean_angle_after, 8.0);
  for (size_t s = 0; s < hair.strands.size(); ++s) {
    const Strand& a = hair.strands[s];
    EXPECT_EQ(a.front(), original.strands[s].front()) << "root fixed";
    EXPECT_GT(a.back().x(), original.strands[s].back().x() + 0.01) << "tip moved towards +x";
    for (size_t i = 0; i < a.size(); ++i) EXPECT_FLOAT_EQ(a[i].z(), 0.19f);
    for (size_t i = 1; i + 1 < a.size(); ++i)  // smooth: small second differences
      EXPECT_LT((a[i - 1] - 2 * a[i] + a[i + 1]).norm(), 0.001);
  }
  // The displacement cap holds.
  HairModel capped = original;
  options.max_displacement = 0.004;
  DeformStrandsToImage(options, maps, shape, nullptr, &capped);
  for (size_t s = 0; s < capped.strands.size(); ++s)
    for (size_t i = 0; i < capped.strands[s].size(); ++i)
      EXPECT_LE((capped.strands[s][i] - original.strands[s][i]).norm(), 0.004 + 1e-6);
}

TEST(Deform, HiddenStrandsAndAgreeingMapsAreLeftAlone) {
  const RoughShape shape = SlabShape();
  HairModel hair = VerticalStrands();
  for (auto& s : hair.strands)
    for (auto& p : s) p.z() = 0.0f;  // 10 cm behind the slab's front: not visible
  const HairModel original = hair;
  const DeformStats hidden = DeformStrandsToImage({}, UniformMap(256, 0.5), shape, nullptr, &hair);
  EXPECT_EQ(hidden.strands_deformed, 0);
  ASSERT_EQ(hair.strands.size(), original.strands.size());
  for (size_t s = 0; s < hair.strands.size(); ++s) EXPECT_EQ(hair.strands[s], original.strands[s]);
  HairModel agree = VerticalStrands();
  const HairModel straight = agree;
  const DeformStats stats = DeformStrandsToImage({}, UniformMap(256, 0.0), shape, nullptr, &agree);
  EXPECT_GT(stats.strands_deformed, 0);
  EXPECT_LT(stats.mean_angle_after, 1e-3);
  for (size_t s = 0; s < agree.strands.size(); ++s)
    for (size_t i = 0; i < agree.strands[s].size(); ++i)
      EXPECT_LT((agree.strands[s][i] - straight.strands[s][i]).norm(), 1e-6);
  DeformOptions bad;
  bad.stay_weight = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
