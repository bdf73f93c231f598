#include "hairgan/photo/align.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/bust/bust.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"
#include "hairgan/photo/face.h"

namespace hairgan {
namespace {

const Bust& TestBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

struct Case {
  double ax, ay, az, scale, tx, ty, noise_px;
};

// Fake detection: the bust landmarks projected at a known pose, mapped back into a "photo" by the
// inverse of a known similarity, with optional Gaussian noise (photo pixels).
std::vector<Eigen::Vector2d> FakeLandmarks(const Case& c, int size, uint64_t seed) {
  Pose pose;
  pose.angle_x_deg = c.ax;
  pose.angle_y_deg = c.ay;
  pose.angle_z_deg = c.az;
  Rng rng(seed);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& m : ProjectBustLandmarks(TestBust(), pose, size)) {
    Eigen::Vector2d q = (m - Eigen::Vector2d(c.tx, c.ty)) / c.scale;
    q += c.noise_px * Eigen::Vector2d(rng.Normal(), rng.Normal());
    out.push_back(q);
  }
  return out;
}

// The fit itself, without the pitch prior (which biases the pitch on purpose).
AlignOptions NoPrior() {
  AlignOptions o;
  o.pitch_prior_deg = 0;
  return o;
}

TEST(AlignToBust, RecoversKnownSimilarityAndRotationExactly) {
  const int size = 512;
  const Case c{8.0, -12.0, 6.0, 1.7, -40.0, 25.0, 0.0};
  const Alignment a = AlignToBust(NoPrior(), FakeLandmarks(c, size, 1), TestBust(), size);
  EXPECT_NEAR(a.scale, c.scale, 1e-4 * c.scale);
  EXPECT_NEAR(a.translation.x(), c.tx, 0.05);
  EXPECT_NEAR(a.translation.y(), c.ty, 0.05);
  EXPECT_NEAR(a.pose.angle_x_deg, c.ax, 0.05);
  EXPECT_NEAR(a.pose.angle_y_deg, c.ay, 0.05);
  EXPECT_NEAR(a.pose.angle_z_deg, c.az, 0.05);
  EXPECT_LT(a.landmark_rms_px, 0.01);
  EXPECT_FALSE(a.clamped);
  EXPECT_FALSE(a.pose.mirror);
  // The pose convention is core/pose.h's: rotation about the box centre.
  const Eigen::Vector3d centre = ModelBox::Center();
  EXPECT_LT((a.bust_pose * centre - centre).norm(), 1e-12);
  EXPECT_LT((a.rotation - a.pose.RotationMatrix()).norm(), 1e-12);
}

TEST(AlignToBust, RecoversPosesWithOnePixelNoise) {
  const int size = 512;
  Rng rng(7);
  for (int k = 0; k < 8; ++k) {
    const Case c{rng.Uniform(-15, 15),
                 rng.Uniform(-15, 15),
                 rng.Uniform(-15, 15),
                 rng.Uniform(0.4, 1.3),
                 rng.Uniform(-80, 80),
                 rng.Uniform(-80, 80),
                 1.0};
    const Alignment a = AlignToBust(NoPrior(), FakeLandmarks(c, size, 100 + k), TestBust(), size);
    SCOPED_TRACE(::testing::Message() << "case " << k << " angles " << c.ax << " " << c.ay << " "
                                      << c.az << " scale " << c.scale);
    EXPECT_NEAR(a.scale, c.scale, 0.01 * c.scale);
    // The translation error is judged where it matters: at the face (the eye midpoint), in model
    // pixels, since the scale error moves points far from the photo origin.
    const Eigen::Vector2d q =
        FakeLandmarks({c.ax, c.ay, c.az, c.scale, c.tx, c.ty, 0}, size, 1)[30];
    const Eigen::Vector2d expected = c.scale * q + Eigen::Vector2d(c.tx, c.ty);
    EXPECT_LT((a.PhotoToModel(q) - expected).norm(), 1.0);
    EXPECT_NEAR(a.pose.angle_x_deg, c.ax, 2.0);
    EXPECT_NEAR(a.pose.angle_y_deg, c.ay, 2.0);
    EXPECT_NEAR(a.pose.angle_z_deg, c.az, 2.0);
    EXPECT_LT(a.landmark_rms_px, 2.5 * c.scale);
  }
}

TEST(AlignToBust, RobustToOneBadLandmark) {
  const int size = 512;
  const Case c{5.0, 10.0, -8.0, 1.2, 10.0, -30.0, 0.0};
  std::vector<Eigen::Vector2d> l = FakeLandmarks(c, size, 3);
  l[3] += Eigen::Vector2d(40, -25);  // a jaw point 40 px off
  const Alignment a = AlignToBust(NoPrior(), l, TestBust(), size);
  EXPECT_NEAR(a.scale, c.scale, 0.01 * c.scale);
  EXPECT_NEAR(a.pose.angle_x_deg, c.ax, 1.0);
  EXPECT_NEAR(a.pose.angle_y_deg, c.ay, 1.0);
  EXPECT_NEAR(a.pose.angle_z_deg, c.az, 1.0);
}

TEST(AlignToBust, PitchPriorShrinksOnlyThePitch) {
  const int size = 512;
  const Case c{12.0, 10.0, -7.0, 1.0, 5.0, -5.0, 0.0};
  const Alignment a = AlignToBust({}, FakeLandmarks(c, size, 1), TestBust(), size);
  EXPECT_EQ(AlignOptions{}.pitch_prior_deg, 10.0);
  EXPECT_GT(a.pose.angle_x_deg, 2.0);
  EXPECT_LT(a.pose.angle_x_deg, 11.0);
  EXPECT_NEAR(a.pose.angle_y_deg, c.ay, 1.5);
  EXPECT_NEAR(a.pose.angle_z_deg, c.az, 1.0);
  // A weaker prior (larger σ) keeps more of the pitch.
  AlignOptions weak;
  weak.pitch_prior_deg = 40;
  const Alignment b = AlignToBust(weak, FakeLandmarks(c, size, 1), TestBust(), size);
  EXPECT_GT(b.pose.angle_x_deg, a.pose.angle_x_deg);
  EXPECT_LT(b.pose.angle_x_deg, c.ax);
}

TEST(AlignToBust, ClampsToTrainingRange) {
  const int size = 512;
  const Case c{0.0, 40.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  const Alignment a = AlignToBust(NoPrior(), FakeLandmarks(c, size, 1), TestBust(), size);
  EXPECT_TRUE(a.clamped);
  EXPECT_DOUBLE_EQ(a.pose.angle_y_deg, 30.0);
  AlignOptions free = NoPrior();
  free.clamp_to_training_range = false;
  EXPECT_NEAR(AlignToBust(free, FakeLandmarks(c, size, 1), TestBust(), size).pose.angle_y_deg, 40.0,
              0.05);
}

TEST(AlignToBust, RejectsWrongLandmarkCount) {
  EXPECT_THROW(AlignToBust({}, std::vector<Eigen::Vector2d>(5), TestBust(), 512), InvalidArgument);
  AlignOptions bad;
  bad.huber_m = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
}

TEST(Alignment, ResizedScalesPixelCoordinates) {
  Alignment a;
  a.size = 512;
  a.scale = 1.5;
  a.translation = {10, -4};
  const Alignment b = a.Resized(1024);
  const Eigen::Vector2d q(100, 200);
  EXPECT_LT((b.PhotoToModel(q) - 2.0 * a.PhotoToModel(q)).norm(), 1e-12);
  EXPECT_LT((a.ModelToPhoto(a.PhotoToModel(q)) - q).norm(), 1e-12);
}

TEST(WarpToModelSpace, PutsPhotoPixelsWhereTheAlignmentSays) {
  // A photo with one bright pixel; after the warp its centre lands at s·q + t.
  Image photo(200, 150, 3, 0.0f);
  for (int c = 0; c < 3; ++c) photo.at(60, 40, c) = 1.0f;
  Alignment a;
  a.size = 256;
  a.scale = 2.0;
  a.translation = {13.0, 7.0};
  std::vector<uint8_t> coverage;
  const Image out = WarpToModelSpace(photo, a, 256, &coverage);
  // Weighted centre of the warped blob.
  double sum = 0, su = 0, sv = 0;
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u) {
      const double x = out.at(u, v, 0);
      sum += x;
      su += x * (u + 0.5);
      sv += x * (v + 0.5);
    }
  ASSERT_GT(sum, 0);
  const Eigen::Vector2d expected = a.PhotoToModel({60.5, 40.5});
  EXPECT_NEAR(su / sum, expected.x(), 0.05);
  EXPECT_NEAR(sv / sum, expected.y(), 0.05);
  // Coverage: the photo spans model pixels [13, 413) × [7, 307) → inside up to the image edge.
  EXPECT_EQ(coverage[10 * 256 + 20], 1);
  EXPECT_EQ(coverage[3 * 256 + 20], 0);
  EXPECT_EQ(coverage[10 * 256 + 5], 0);
  // Shrinking (area pre-filter path) keeps the mean brightness of a flat photo.
  Image grey(400, 400, 3, 0.5f);
  a.scale = 0.5;
  a.translation = {20, 20};
  const Image small = WarpToModelSpace(grey, a, 256);
  EXPECT_NEAR(small.at(100, 100, 1), 0.5f, 1e-5);
  EXPECT_EQ(small.at(10, 10, 1), 0.0f);
}

}  // namespace
}  // namespace hairgan
