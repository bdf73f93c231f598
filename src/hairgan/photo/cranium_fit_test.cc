#include "hairgan/photo/cranium_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/pose.h"

namespace hairgan {
namespace {

constexpr int kSize = 512;

const Bust& Default() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

const std::vector<float>& Depth() {
  static const std::vector<float> depth = BustDepthMap(Default(), kSize);
  return depth;
}

// A depth map's silhouette, each row's span widened by `grow_px` on both sides (narrowed when
// negative; by `right_px` on the image's right, the subject's left, when given), as a matte.
Image Outline(const std::vector<float>& depth, int grow_px, std::optional<int> right_px = {}) {
  Image out(kSize, kSize, 1);
  for (int v = 0; v < kSize; ++v) {
    int lo = kSize, hi = -1;
    for (int u = 0; u < kSize; ++u)
      if (depth[static_cast<size_t>(v) * kSize + u] > 0) lo = std::min(lo, u), hi = std::max(hi, u);
    const int end = std::min(kSize - 1, hi + right_px.value_or(grow_px));
    for (int u = std::max(0, lo - grow_px); u <= end; ++u) out.at(u, v) = 1;
  }
  return out;
}
Image Outline(int grow_px, std::optional<int> right_px = {}) {
  return Outline(Depth(), grow_px, right_px);
}

std::vector<uint8_t> ToMask(const Image& outline) {
  std::vector<uint8_t> mask(outline.pixels.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = outline.pixels[i] > 0.5f;
  return mask;
}

TEST(CraniumFit, AWideOutlineKeepsTheCranium) {
  const double px = ImageCamera(kSize).pixel_size();
  const int grow = 14;  // ≈ 2 cm of hair beside the bust
  const CraniumFit fit = FitCranium({}, Default(), Depth(), Outline(grow), {}, {});
  EXPECT_EQ(fit.scale, 1.0);
  EXPECT_EQ(fit.rows_measured, 9);
  EXPECT_NEAR(fit.margin_right_m, grow * px, 1.5 * px);
  EXPECT_NEAR(fit.margin_left_m, grow * px, 1.5 * px);
  EXPECT_EQ(
      DescribeCraniumFit(fit).rfind("bust cranium: as given (the head in the photo leaves ", 0),
      0u);
  CraniumFit narrowed;
  narrowed.scale = 0.881;
  narrowed.rows_measured = 9;
  narrowed.margin_right_m = 0.0057;
  narrowed.margin_left_m = -0.0113;
  EXPECT_EQ(DescribeCraniumFit(narrowed),
            "bust cranium: 0.881 of the USC head's width (the head in the photo leaves 5.7 mm / "
            "-11.3 mm beside the bust's temples, right / left)");
  EXPECT_EQ(DescribeCraniumFit(CraniumFit{}),
            "bust cranium: as given (the head's width not measured)");
}

TEST(CraniumFit, AnOutlineAsWideAsTheBustNarrowsItByTheHairLayer) {
  // The default bust is 0.203 m wide at the temples: 8 mm less on each side is a scale of about
  // 1 − 0.008 / 0.1 = 0.92 (the rows' half-widths are 0.09–0.1 m); with the outline 3 mm inside the
  // bust the deficit is 11 mm instead of 8.
  const double px = ImageCamera(kSize).pixel_size();
  const CraniumFit flush = FitCranium({}, Default(), Depth(), Outline(0), {}, {});
  EXPECT_NEAR(flush.scale, 0.92, 0.01);
  EXPECT_NEAR(flush.margin_left_m, 0, 1.5 * px);
  const CraniumFit inside = FitCranium({}, Default(), Depth(), Outline(-2), {}, {});
  EXPECT_NEAR(inside.scale, 1 - (1 - flush.scale) * (0.008 + 2 * px) / 0.008, 0.006);
  EXPECT_NEAR(inside.margin_right_m, -2 * px, 1.5 * px);
  // Clamped at min_scale.
  const CraniumFit clamped = FitCranium({}, Default(), Depth(), Outline(-12), {}, {});
  EXPECT_EQ(clamped.scale, CraniumFitOptions{}.min_scale);
  // The hair mask stands in for a missing matte.
  const CraniumFit from_mask = FitCranium({}, Default(), Depth(), Image(), ToMask(Outline(0)), {});
  EXPECT_NEAR(from_mask.scale, flush.scale, 1e-9);
}

TEST(CraniumFit, TheHeadsWidthCountsNotItsPlace) {
  // An outline as wide as the bust plus 8 mm on each side but shifted 8 mm to one side (a head
  // off the bust's centre line) needs no narrowing: the mean margin is 8 mm.
  const double px = ImageCamera(kSize).pixel_size();
  const int hair = static_cast<int>(std::lround(0.008 / px));
  const CraniumFit shifted = FitCranium({}, Default(), Depth(), Outline(0, 2 * hair), {}, {});
  EXPECT_GT(shifted.scale, 0.99);
  EXPECT_NEAR(shifted.margin_right_m, 0, 1.5 * px);
  EXPECT_NEAR(shifted.margin_left_m, 2 * hair * px, 1.5 * px);
  // Without a hair mask over the bust the outline may be a cap's or a bald head's: no move.
  EXPECT_EQ(shifted.hair_on_bust, 0);
  EXPECT_EQ(shifted.shift_m, 0);
  // Under hair (the mask covers the bust), the cranium moves 8 mm to the subject's left, where the
  // outline has room: 8 mm each side then.
  const std::vector<uint8_t> hair_mask = ToMask(Outline(0));
  const CraniumFit moved = FitCranium({}, Default(), Depth(), Outline(0, 2 * hair), hair_mask, {});
  EXPECT_GT(moved.hair_on_bust, 0.95);
  EXPECT_NEAR(moved.shift_m, hair * px, 1.5 * px);
  EXPECT_GT(moved.scale, 0.99);
  EXPECT_NE(DescribeCraniumFit(moved).find("moved 8."), std::string::npos)
      << DescribeCraniumFit(moved);
  // Mirrored: to the right. At most max_shift_m. A centred outline: no move.
  EXPECT_NEAR(FitCranium({}, Default(), Depth(), Outline(2 * hair, 0), hair_mask, {}).shift_m,
              -hair * px, 1.5 * px);
  CraniumFitOptions small;
  small.max_shift_m = 0.003;
  EXPECT_NEAR(FitCranium(small, Default(), Depth(), Outline(0, 2 * hair), hair_mask, {}).shift_m,
              0.003, 1e-9);
  EXPECT_NEAR(FitCranium({}, Default(), Depth(), Outline(0), hair_mask, {}).shift_m, 0, 1e-9);
  // A stray blob 3 cm out beyond a gap is not the head's edge.
  Image blob = Outline(0);
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < 6; ++u) {
      int hi = -1;
      for (int w = 0; w < kSize; ++w)
        if (Depth()[static_cast<size_t>(v) * kSize + w] > 0) hi = w;
      if (hi >= 0 && hi + 21 + u < kSize) blob.at(hi + 21 + u, v) = 1;
    }
  EXPECT_NEAR(FitCranium({}, Default(), Depth(), blob, {}, {}).scale,
              FitCranium({}, Default(), Depth(), Outline(0), {}, {}).scale, 1e-9);
}

TEST(CraniumFit, FollowsTheHeadsRollAndYaw) {
  // The rows run along the posed bust's horizontal: a rolled or turned head flush with its
  // outline needs the same 8 mm as the upright one (0.92 at the default width).
  const double upright = FitCranium({}, Default(), Depth(), Outline(0), {}, {}).scale;
  Pose roll;
  roll.angle_z_deg = 10;
  Pose yaw;
  yaw.angle_y_deg = 20;
  for (const Pose& pose : {roll, yaw}) {
    const Bust posed = PoseBust(pose, Default());
    const std::vector<float> depth = BustDepthMap(posed, kSize);
    const CraniumFit fit = FitCranium({}, posed, depth, Outline(depth, 0), {}, {});
    EXPECT_EQ(fit.rows_measured, 9);
    EXPECT_NEAR(fit.scale, upright, 0.015) << pose.angle_y_deg << " " << pose.angle_z_deg;
  }
}

TEST(CraniumFit, UnseenSidesAreNotMeasured) {
  // Outside the photo everywhere: nothing measured, the cranium stays.
  const std::vector<uint8_t> none(static_cast<size_t>(kSize) * kSize, 0);
  const CraniumFit fit = FitCranium({}, Default(), Depth(), Outline(0), {}, none);
  EXPECT_EQ(fit.rows_measured, 0);
  EXPECT_EQ(fit.scale, 1.0);
  // One side cut off by the photo's edge: the other side's need counts for both.
  std::vector<uint8_t> right_half(none.size(), 0);
  for (int v = 0; v < kSize; ++v)
    for (int u = kSize / 2 - 20; u < kSize; ++u) right_half[static_cast<size_t>(v) * kSize + u] = 1;
  const CraniumFit one = FitCranium({}, Default(), Depth(), Outline(0), {}, right_half);
  EXPECT_EQ(one.rows_measured, 9);
  EXPECT_TRUE(std::isnan(one.margin_right_m));  // not measured
  EXPECT_NE(DescribeCraniumFit(one).find("leaves not seen / "), std::string::npos)
      << DescribeCraniumFit(one);
  EXPECT_NEAR(one.scale, 0.92, 0.01);
  // Turned off.
  CraniumFitOptions off;
  off.enabled = false;
  EXPECT_EQ(FitCranium(off, Default(), Depth(), Outline(-4), {}, {}).scale, 1.0);
}

TEST(CraniumFit, OptionsAndShapesChecked) {
  CraniumFitOptions o;
  o.min_scale = 0.8;
  EXPECT_THROW(FitCranium(o, Default(), Depth(), Outline(0), {}, {}), InvalidArgument);
  o = CraniumFitOptions{};
  o.hair_m = -0.001;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = CraniumFitOptions{};
  o.bottom_y = 1.78;  // inside the bust's narrowing ramp
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = CraniumFitOptions{};
  o.max_shift_m = 0.031;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = CraniumFitOptions{};
  o.min_hair_for_shift = 1.1;
  EXPECT_THROW(o.Check(), InvalidArgument);
  EXPECT_THROW(FitCranium({}, Default(), Depth(), Image(kSize / 2, kSize / 2, 1), {}, {}),
               InvalidArgument);
  EXPECT_THROW(FitCranium({}, Default(), Depth(), Image(), {}, {}), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
