#include "hairgan/synth/fit_to_mask.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/synth/synth_test_util.h"

namespace hairgan {
namespace {

using synth_test::Dilate;
using synth_test::MaskMaps;
using synth_test::Recall;
using synth_test::SeenSilhouette;

constexpr int kSize = 128;

// A short hairstyle whose mask reaches 5 px (about 2.3 cm) beyond its outline: the fit grows it
// out to the mask, keeps the roots and keeps every point outside the bust. Measured: recall 0.692
// before, 0.847 after; mean scale 1.53.
TEST(FitToMask, HairGrowsOutToAWiderMask) {
  const Bust bust = Bust::Procedural();
  const std::vector<float> depth = BustDepthMap(bust, kSize);
  HairModel hair = synth_test::SyntheticHairstyle(bust, 1500, 0.06, 0.10, 0.01, 7);
  const HairModel grown = hair;
  const std::vector<uint8_t> mask = Dilate(kSize, SeenSilhouette(hair, depth, kSize), 5);
  const double before = Recall(mask, Dilate(kSize, SeenSilhouette(hair, depth, kSize), 1));
  const FitStats stats = FitStrandsToMask(FitOptions{}, MaskMaps(mask, depth, kSize), bust, &hair);
  const double after = Recall(mask, Dilate(kSize, SeenSilhouette(hair, depth, kSize), 1));
  std::printf(
      "recall of a 5 px wider mask: %.3f before, %.3f after the fit; mean scale %.2f, "
      "%lld points moved, largest shift %.1f mm\n",
      before, after, stats.mean_scale, (long long)stats.points_moved, 1000 * stats.largest_shift);
  EXPECT_LT(before, 0.85);
  EXPECT_GT(after, before + 0.08);
  EXPECT_GT(stats.mean_scale, 1.2);
  EXPECT_LE(stats.largest_shift, FitOptions{}.max_shift + 1e-9);
  ASSERT_EQ(hair.strands.size(), grown.strands.size());
  for (size_t i = 0; i < hair.strands.size(); ++i) {
    ASSERT_EQ(hair.strands[i].size(), grown.strands[i].size());
    EXPECT_EQ(hair.strands[i][0], grown.strands[i][0]) << "strand " << i << ": the root moved";
    for (const Eigen::Vector3f& p : hair.strands[i])
      ASSERT_GT(bust.SignedDistance(p.cast<double>()), -1e-4) << "strand " << i;  // roots: 0
  }
}

// A mask that is the hair's own outline leaves the hair nearly as it is.
TEST(FitToMask, HairThatFillsTheMaskStays) {
  const Bust bust = Bust::Procedural();
  const std::vector<float> depth = BustDepthMap(bust, kSize);
  HairModel hair = synth_test::SyntheticHairstyle(bust, 1500, 0.06, 0.10, 0.01, 7);
  const HairModel grown = hair;
  const std::vector<uint8_t> mask = SeenSilhouette(hair, depth, kSize);
  const FitStats stats = FitStrandsToMask(FitOptions{}, MaskMaps(mask, depth, kSize), bust, &hair);
  EXPECT_LT(stats.mean_scale, 1.05);
  double largest = 0;
  for (size_t i = 0; i < hair.strands.size(); ++i)
    for (size_t j = 0; j < hair.strands[i].size(); ++j)
      largest = std::max(largest, double((hair.strands[i][j] - grown.strands[i][j]).norm()));
  EXPECT_LT(largest, ImageCamera(kSize).pixel_size() * 1.5) << "m";
}

TEST(FitToMask, RejectsBadOptionsAndMaps) {
  const Bust bust = Bust::Procedural();
  HairModel hair;
  FitOptions bad;
  bad.max_scale = 0.5;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = FitOptions{};
  bad.angle_bins = 4;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = FitOptions{};
  bad.max_shift = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  EXPECT_THROW(FitStrandsToMask(FitOptions{}, Maps(3, 16, 16), bust, &hair), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
