#include "hairgan/synth/fill_mask.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/synth/front_view.h"
#include "hairgan/synth/synth_test_util.h"

namespace hairgan {
namespace {

using synth_test::Dilate;
using synth_test::MaskMaps;
using synth_test::Recall;
using synth_test::SeenSilhouette;

constexpr int kSize = 256;

// The pixels of a fringe over the forehead: between the outer brows, from 5 mm above the brows'
// top up to 8 cm above it (into the hair).
std::vector<uint8_t> Fringe(const Bust& bust) {
  const ImageCamera camera(kSize);
  const std::vector<Eigen::Vector3d> l = bust.Landmarks();
  double brow_top = -1e9;
  for (int i = 17; i <= 26; ++i) brow_top = std::max(brow_top, l[i].y());
  std::vector<uint8_t> out(static_cast<size_t>(kSize) * kSize, 0);
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u) {
      const Eigen::Vector2d p = camera.PixelCenter(u, v);
      out[static_cast<size_t>(v) * kSize + u] = p.x() > l[17].x() && p.x() < l[26].x() &&
                                                p.y() > brow_top + 0.005 && p.y() < brow_top + 0.08;
    }
  return out;
}

// A short cut with a bare forehead under a mask that has a fringe: strands are added that cover
// the fringe, rooted on the scalp, outside the bust, running down as the map says.
TEST(FillBareMask, AFringeTheHairLacksIsGrownOverTheForehead) {
  const Bust bust = Bust::Procedural();
  const std::vector<float> depth = BustDepthMap(bust, kSize);
  const std::vector<uint8_t> fringe = Fringe(bust);
  // The short cut without the strands seen over the fringe's pixels: a bare forehead.
  HairModel hair;
  for (Strand& strand : synth_test::SyntheticHairstyle(bust, 3000, 0.03, 0.05, 0.005, 3).strands) {
    HairModel one;
    one.strands.push_back(strand);
    if (Recall(SeenSilhouette(one, depth, kSize), fringe) == 0)
      hair.strands.push_back(std::move(strand));
  }
  const size_t grown = hair.strands.size();
  std::vector<uint8_t> mask = Dilate(kSize, SeenSilhouette(hair, depth, kSize), 1);
  for (size_t i = 0; i < mask.size(); ++i) mask[i] |= fringe[i];
  // The fringe's part that the hair leaves bare.
  std::vector<uint8_t> bare = fringe;
  const std::vector<uint8_t> before = Dilate(kSize, SeenSilhouette(hair, depth, kSize), 1);
  for (size_t i = 0; i < bare.size(); ++i) bare[i] = bare[i] && !before[i];
  const FillStats stats = FillBareMask(FillOptions{}, MaskMaps(mask, depth, kSize), bust, &hair);
  const double recall = Recall(bare, Dilate(kSize, SeenSilhouette(hair, depth, kSize), 1));
  int64_t bare_count = 0;
  for (uint8_t b : bare) bare_count += b;
  std::printf(
      "fringe: %lld bare px, %lld strands added, %lld seeds without a root; recall of the "
      "bare fringe %.3f\n",
      (long long)bare_count, (long long)stats.strands_added, (long long)stats.seeds_without_root,
      recall);
  ASSERT_GT(bare_count, 500);
  EXPECT_GT(stats.strands_added, 20);
  EXPECT_GT(recall, 0.9);
  for (size_t i = grown; i < hair.strands.size(); ++i) {
    const Strand& s = hair.strands[i];
    EXPECT_TRUE(bust.OnScalp(s[0].cast<double>(), 0.003))
        << "strand " << i << ": root off the scalp";
    EXPECT_LT(s.back().y(), s[0].y()) << "strand " << i << ": runs up";
    for (const Eigen::Vector3f& p : s)
      ASSERT_GT(bust.SignedDistance(p.cast<double>()), -1e-4) << "strand " << i;
  }
}

// A mask that the hair already covers gets nothing.
TEST(FillBareMask, ACoveredMaskGetsNoStrands) {
  const Bust bust = Bust::Procedural();
  const std::vector<float> depth = BustDepthMap(bust, kSize);
  HairModel hair = synth_test::SyntheticHairstyle(bust, 3000, 0.03, 0.05, 0.005, 3);
  const size_t grown = hair.strands.size();
  const std::vector<uint8_t> mask = SeenSilhouette(hair, depth, kSize);
  const FillStats stats = FillBareMask(FillOptions{}, MaskMaps(mask, depth, kSize), bust, &hair);
  EXPECT_EQ(stats.strands_added, 0);
  EXPECT_EQ(hair.strands.size(), grown);
}

// Hair the photo shows above the head's outline, running across and a little up away from the
// middle (a side sweep over the top): traced from there, a strand would root on the top of the
// head and then rise in the plane of that root (to 57 mm over the outline before the fill ended
// such paths). Now no point stands more than 20 mm over the bust's outline: the 12 mm of hair
// over the top that the fill allows, its layer (≤ 6 mm) and a pixel.
TEST(FillBareMask, StrandsDoNotRiseOverTheHeadsOutline) {
  const Bust bust = Bust::Procedural();
  const std::vector<float> depth = BustDepthMap(bust, kSize);
  const ImageCamera camera(kSize);
  // The top of the bust's outline in each pixel column.
  std::vector<double> outline_top(kSize, -1e9);
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u)
      if (depth[static_cast<size_t>(v) * kSize + u] > 0)
        outline_top[u] = std::max(outline_top[u], camera.PixelCenter(u, v).y());
  const double top = outline_top[kSize / 2];
  Maps maps(4, kSize, kSize);
  int64_t band = 0, above = 0;
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u) {
      const Eigen::Vector2d p = camera.PixelCenter(u, v);
      const size_t i = static_cast<size_t>(v) * kSize + u;
      maps.at(3, v, u) = depth[i];
      if (std::abs(p.x()) > 0.07 || p.y() < top - 0.02 || p.y() > top + 0.025) continue;
      // Across, rising 0.3 per unit away from x = 0.
      const Eigen::Vector2d d = Eigen::Vector2d(p.x() > 0 ? 1 : -1, 0.3).normalized();
      maps.at(0, v, u) = static_cast<float>(0.5 * (d.x() + 1));
      maps.at(1, v, u) = static_cast<float>(0.5 * (d.y() + 1));
      maps.at(2, v, u) = 1;
      ++band;
      above += depth[i] == 0;
    }
  ASSERT_GT(above, 400);  // the band reaches well above the outline
  HairModel hair;
  const FillStats stats = FillBareMask(FillOptions{}, maps, bust, &hair);
  int64_t standing = 0;
  double highest = -1;
  for (const Strand& s : hair.strands)
    for (const Eigen::Vector3f& p : s) {
      int u, v;
      synth_internal::PixelOf(camera, kSize, p.cast<double>(), &u, &v);
      ASSERT_TRUE(u >= 0 && u < kSize && outline_top[u] > -1e8);
      const double over = p.y() - outline_top[u];
      highest = std::max(highest, over);
      standing += over > 0.020;
    }
  std::printf(
      "over the head: %lld band px (%lld off the bust), %lld strands, %lld points more "
      "than 20 mm over the outline (the highest %.1f mm)\n",
      (long long)band, (long long)above, (long long)stats.strands_added, (long long)standing,
      1000 * highest);
  EXPECT_GT(stats.strands_added, 20);  // the band over the head is filled
  EXPECT_EQ(standing, 0);
}

TEST(FillBareMask, RejectsBadOptionsAndMaps) {
  FillOptions bad;
  bad.step = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = FillOptions{};
  bad.strand_cover_px = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  HairModel hair;
  EXPECT_THROW(FillBareMask(FillOptions{}, Maps(3, 16, 16), Bust::Procedural(), &hair),
               InvalidArgument);
}

}  // namespace
}  // namespace hairgan
