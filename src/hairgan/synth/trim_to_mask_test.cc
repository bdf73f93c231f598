#include "hairgan/synth/trim_to_mask.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {
namespace {

// Maps [4, S, S] whose direction channels say "hair" for pixel columns < `hair_columns` and
// whose bust depth (channel 3) is `bust_depth` everywhere (0 = no bust).
Maps TestMaps(int s, int hair_columns, float bust_depth) {
  Maps maps(4, s, s);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const bool hair = u < hair_columns;
      maps.at(0, v, u) = hair ? 0.5f : 0.0f;  // (0, −1): hair points down
      maps.at(1, v, u) = 0.0f;                // both 0: no hair (DecodeMaps)
      maps.at(2, v, u) = hair ? 1.0f : 0.0f;
      maps.at(3, v, u) = bust_depth;
    }
  return maps;
}

// A horizontal strand at height y and depth z from x0 to x1, 41 points.
Strand Horizontal(double x0, double x1, double y, double z) {
  Strand s;
  for (int i = 0; i <= 40; ++i)
    s.emplace_back(static_cast<float>(x0 + (x1 - x0) * i / 40.0), static_cast<float>(y),
                   static_cast<float>(z));
  return s;
}

TEST(TrimToMask, StrandsEndWhereTheMaskEnds) {
  const int s = 128;
  const ImageCamera camera(s);
  const Maps maps = TestMaps(s, 64, 0.0f);  // hair on the left half of the picture
  const double x_edge = ModelBox::Origin().x() + 64 * camera.pixel_size();
  HairModel hair;
  hair.strands.push_back(Horizontal(x_edge - 0.10, x_edge + 0.10, 1.7, 0.0));  // crosses the edge
  hair.strands.push_back(Horizontal(x_edge - 0.10, x_edge - 0.05, 1.6, 0.0));  // inside
  hair.strands.push_back(Horizontal(x_edge + 0.05, x_edge + 0.10, 1.6, 0.0));  // root outside
  TrimOptions options;
  options.keep_root_length = 0.02;  // the third keeps 2 cm, then is cut: 2 cm ≥ min_length
  const TrimStats stats = TrimStrandsToMask(options, maps, &hair);
  EXPECT_EQ(stats.strands_cut, 2);
  EXPECT_EQ(stats.strands_removed, 0);
  ASSERT_EQ(hair.strands.size(), 3u);
  EXPECT_EQ(hair.strands[1].size(), 41u);
  // 5 cm in 40 steps: points 0..16 lie within 2 cm of the root.
  EXPECT_EQ(hair.strands[2].size(), 17u);
  // With a shorter root part than min_length, the third is removed.
  HairModel again;
  again.strands.push_back(Horizontal(x_edge + 0.05, x_edge + 0.10, 1.6, 0.0));
  options.keep_root_length = 0.005;
  EXPECT_EQ(TrimStrandsToMask(options, maps, &again).strands_removed, 1);
  EXPECT_TRUE(again.strands.empty());
  // The cut strand ends within the tolerance (1 px) past the mask's edge.
  const double tip = hair.strands[0].back().x();
  EXPECT_LT(tip, x_edge + (options.tolerance_px + 1) * camera.pixel_size());
  EXPECT_GT(tip, x_edge - camera.pixel_size());
}

TEST(TrimToMask, HairBehindTheBustIsNotSeen) {
  const int s = 128;
  const ImageCamera camera(s);
  // The bust's surface is at depth 0.6 of the box in front of every pixel; a strand behind it
  // (z below that surface) is hidden and kept whole, one in front of it is cut.
  const Maps maps = TestMaps(s, 64, 0.6f);
  const double z_surface = ModelBox::Origin().z() + 0.6 * ModelBox::Size().z();
  const double x_edge = ModelBox::Origin().x() + 64 * camera.pixel_size();
  HairModel hair;
  hair.strands.push_back(Horizontal(x_edge - 0.1, x_edge + 0.1, 1.7, z_surface - 0.05));
  hair.strands.push_back(Horizontal(x_edge - 0.1, x_edge + 0.1, 1.7, z_surface + 0.05));
  const TrimStats stats = TrimStrandsToMask({}, maps, &hair);
  EXPECT_EQ(stats.strands_cut, 1);
  EXPECT_EQ(hair.strands[0].size(), 41u);
  EXPECT_LT(hair.strands[1].size(), 41u);
  TrimOptions off;
  off.enabled = false;
  EXPECT_EQ(TrimStrandsToMask(off, maps, &hair).strands_cut, 0);
  EXPECT_THROW(TrimStrandsToMask({}, Maps(3, s, s), &hair), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
