#include "hairgan/photo/hair_mask.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/pose.h"
#include "hairgan/core/random.h"
#include "hairgan/photo/align.h"

namespace hairgan {
namespace {

const Bust& TestBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

// A synthetic aligned portrait of the (unposed) bust: grey-blue noisy background, skin on the
// bust, and striped light-brown "hair" (a colour not far from the skin) within 3.5 cm of the head
// silhouette, from above the brows down the sides to the chin, leaving the face free. Returns the
// image and the true hair region.
Image SyntheticPortrait(int s, const std::vector<float>& depth, std::vector<uint8_t>* hair) {
  const ImageCamera camera(s);
  const std::vector<Eigen::Vector2d> l = ProjectBustLandmarks(TestBust(), Pose(), s);
  double brow_v = 1e9;
  for (int i = 17; i < 27; ++i) brow_v = std::min(brow_v, l[i].y());
  const double hairline_v = brow_v - 0.015 / camera.pixel_size();
  const double chin_v = l[8].y();
  const double face_half = 0.5 * (l[16].x() - l[0].x());
  const double face_u = 0.5 * (l[16].x() + l[0].x());
  const int reach = static_cast<int>(0.035 / camera.pixel_size());
  Rng rng(5);
  Image image(s, s, 3);
  hair->assign(static_cast<size_t>(s) * s, 0);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      float rgb[3] = {0.62f, 0.66f, 0.72f};
      if (depth[i] > 0) {
        rgb[0] = 0.86f;
        rgb[1] = 0.66f;
        rgb[2] = 0.56f;
      }
      const bool face = std::abs(u + 0.5 - face_u) < face_half && v > hairline_v;
      bool near_head = false;
      if (v < chin_v && !face) {
        for (int dv = -reach; dv <= reach && !near_head; ++dv)
          for (int du = -reach; du <= reach && !near_head; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= s || vv >= s || du * du + dv * dv > reach * reach)
              continue;
            near_head = depth[static_cast<size_t>(vv) * s + uu] > 0 && vv < chin_v;
          }
      }
      if (near_head) {
        (*hair)[i] = 1;
        // Strands running diagonally, period 5 px.
        const float stripe = 0.5f + 0.5f * std::sin(2 * M_PI * (u + 0.6 * v) / 5.0);
        rgb[0] = 0.50f + 0.15f * stripe;
        rgb[1] = 0.38f + 0.10f * stripe;
        rgb[2] = 0.26f + 0.06f * stripe;
      }
      for (int k = 0; k < 3; ++k)
        image.at(u, v, k) = std::clamp(rgb[k] + 0.02f * static_cast<float>(rng.Normal()), 0.f, 1.f);
    }
  return image;
}

TEST(EstimateHairMask, FindsTheHairCapOfASyntheticPortrait) {
  const int s = 256;
  const std::vector<float> depth = BustDepthMap(TestBust(), s);
  std::vector<uint8_t> truth;
  const Image image = SyntheticPortrait(s, depth, &truth);
  const std::vector<Eigen::Vector2d> landmarks = ProjectBustLandmarks(TestBust(), Pose(), s);
  HairMaskSeeds seeds;
  const std::vector<uint8_t> mask = EstimateHairMask({}, image, landmarks, depth, {}, &seeds);
  size_t both = 0, either = 0, hair = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    both += mask[i] && truth[i];
    either += mask[i] || truth[i];
    hair += truth[i];
  }
  ASSERT_GT(hair, 2000u);
  const double iou = static_cast<double>(both) / either;
  EXPECT_GT(iou, 0.8) << "IoU " << iou;
  // Seeds: the crown is definite hair and lies inside the true hair.
  size_t crown = 0, crown_in_hair = 0;
  for (size_t i = 0; i < seeds.labels.size(); ++i)
    if (seeds.labels[i] == 1) {
      ++crown;
      crown_in_hair += truth[i];
    }
  EXPECT_GT(crown, 50u);
  EXPECT_EQ(crown_in_hair, crown);
}

// The lengths are relative to the face: doubling every length together with the reference
// interocular distance leaves the mask as it was; a twentieth of the lengths alone changes it.
TEST(EstimateHairMask, LengthsAreRelativeToTheFacesInterocularDistance) {
  const int s = 256;
  const std::vector<float> depth = BustDepthMap(TestBust(), s);
  std::vector<uint8_t> truth;
  const Image image = SyntheticPortrait(s, depth, &truth);
  const std::vector<Eigen::Vector2d> landmarks = ProjectBustLandmarks(TestBust(), Pose(), s);
  auto scaled = [](double f, bool reference) {
    HairMaskOptions o;
    for (double* m : {&o.crown_erode_m, &o.hair_band_m, &o.max_hair_reach_m, &o.texture_radius_m,
                      &o.face_margin_m, &o.forehead_strip_m, &o.skin_reach_m})
      *m *= f;
    o.reference_iod_m = reference ? 0.088 * f : 0.088;  // the bust's eyes are 88 mm apart
    return o;
  };
  const std::vector<uint8_t> base = EstimateHairMask(scaled(1, true), image, landmarks, depth);
  EXPECT_EQ(EstimateHairMask(scaled(2, true), image, landmarks, depth), base);
  const std::vector<uint8_t> other = EstimateHairMask(scaled(0.05, false), image, landmarks, depth);
  size_t differ = 0, hair = 0;
  for (size_t i = 0; i < base.size(); ++i) {
    differ += base[i] != other[i];
    hair += base[i];
  }
  EXPECT_GT(differ, hair / 50) << "a twentieth of the lengths: " << differ << " of " << hair
                               << " px differ";
  HairMaskOptions bad;
  bad.reference_iod_m = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
}

TEST(EstimateHairMask, RejectsInconsistentInputs) {
  const int s = 128;
  const std::vector<float> depth = BustDepthMap(TestBust(), s);
  const std::vector<Eigen::Vector2d> landmarks = ProjectBustLandmarks(TestBust(), Pose(), s);
  const Image image(s, s, 3, 0.5f);
  EXPECT_THROW(EstimateHairMask({}, image, landmarks, std::vector<float>(10)), InvalidArgument);
  EXPECT_THROW(EstimateHairMask({}, image, std::vector<Eigen::Vector2d>(3), depth),
               InvalidArgument);
  EXPECT_THROW(EstimateHairMask({}, Image(s, s / 2, 3), landmarks, depth), InvalidArgument);
  HairMaskOptions bad;
  bad.max_hair_reach_m = 0.01;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  auto message = [](const HairMaskOptions& options) {
    try {
      options.Check();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  HairMaskOptions wide;
  wide.crown_half_width = 0;
  EXPECT_NE(message(wide).find("crown_half_width"), std::string::npos) << message(wide);
  HairMaskOptions long_hair;
  long_hair.long_hair_below_chin = -0.1;
  EXPECT_NE(message(long_hair).find("long_hair_below_chin"), std::string::npos)
      << message(long_hair);
  HairMaskOptions cap;
  cap.lock_band = 0;
  EXPECT_NE(message(cap).find("headwear options"), std::string::npos) << message(cap);
}

}  // namespace
}  // namespace hairgan
