#include "hairgan/orient/direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double AngleBetween(float ax, float ay, float bx, float by) {
  const double dot = (ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by));
  return std::acos(std::clamp(dot, -1.0, 1.0));
}

TEST(ResolveAmbiguity, RandomlyFlippedFieldIsFlippedBackToTheReference) {
  const int w = 40, h = 30;
  Rng rng(1);
  OrientationField field;
  field.width = w;
  field.height = h;
  DirectionField truth(w, h), reference(w, h);
  for (int i = 0; i < w * h; ++i) {
    const double phi = rng.Uniform(0, 2 * kPi);  // true growth direction
    truth.dx[i] = static_cast<float>(std::cos(phi));
    truth.dy[i] = static_cast<float>(std::sin(phi));
    // The undirected orientation loses the sign: θ = φ mod π, i.e. flipped about half the time.
    field.angle.push_back(static_cast<float>(std::fmod(phi, kPi)));
    field.confidence.push_back(static_cast<float>(rng.Uniform()));
    // A rough reference: the truth rotated by up to ±80°, of random length.
    const double psi = phi + rng.Uniform(-80, 80) * kDeg;
    const double length = rng.Uniform(0.1, 3.0);
    reference.dx[i] = static_cast<float>(length * std::cos(psi));
    reference.dy[i] = static_cast<float>(length * std::sin(psi));
  }
  const DirectionField resolved = ResolveAmbiguity(field, reference);
  int flipped = 0;
  for (int i = 0; i < w * h; ++i) {
    EXPECT_NEAR(resolved.dx[i], truth.dx[i], 1e-5) << i;
    EXPECT_NEAR(resolved.dy[i], truth.dy[i], 1e-5) << i;
    EXPECT_EQ(resolved.confidence[i], field.confidence[i]);
    flipped += std::cos(field.angle[i]) * truth.dx[i] < 0 ? 1 : 0;
  }
  EXPECT_GT(flipped, w * h / 3);  // the test really exercised flips
}

TEST(ResolveAmbiguity, ZeroReferenceUsesTheFallback) {
  OrientationField field;
  field.width = 1;
  field.height = 1;
  field.angle = {static_cast<float>(kPi / 2)};  // vertical
  field.confidence = {1.0f};
  const DirectionField down = ResolveAmbiguity(field, DirectionField(1, 1));  // default (0, −1)
  EXPECT_NEAR(down.dy[0], -1.0f, 1e-6);
  const DirectionField up = ResolveAmbiguity(field, DirectionField(1, 1), 0.0f, 1.0f);
  EXPECT_NEAR(up.dy[0], 1.0f, 1e-6);
  EXPECT_THROW(ResolveAmbiguity(field, DirectionField(2, 1)), InvalidArgument);
}

// A field with a disk of unknown (confidence 0, garbage direction) pixels.
DirectionField FieldWithHole(int size, double cx, double cy, double radius, Rng& rng,
                             double (*angle_at)(int u, int v)) {
  DirectionField field(size, size);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      const bool hole = std::hypot(u - cx, v - cy) < radius;
      const double phi = hole ? rng.Uniform(0, 2 * kPi) : angle_at(u, v);
      field.dx[i] = static_cast<float>(std::cos(phi));
      field.dy[i] = static_cast<float>(std::sin(phi));
      field.confidence[i] = hole ? 0.0f : static_cast<float>(rng.Uniform(0.5, 1.0));
    }
  }
  return field;
}

TEST(DiffuseDirections, ConstantFieldFillsAHoleWithinTwoDegrees) {
  const int size = 96;
  Rng rng(2);
  const DirectionField field =
      FieldWithHole(size, 40, 50, 18, rng, [](int, int) { return 30 * kDeg; });
  // Mask: everything except a band on the right (must stay (0, 0)).
  std::vector<uint8_t> mask(size * size, 1);
  for (int v = 0; v < size; ++v) {
    for (int u = 80; u < size; ++u) mask[v * size + u] = 0;
  }
  const DirectionField filled = DiffuseDirections(DiffuseOptions(), field, mask);
  double worst = 0;
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      if (!mask[i]) {
        EXPECT_EQ(filled.dx[i], 0.0f);
        EXPECT_EQ(filled.dy[i], 0.0f);
        continue;
      }
      EXPECT_NEAR(std::hypot(filled.dx[i], filled.dy[i]), 1.0, 1e-5);
      worst = std::max(worst, AngleBetween(filled.dx[i], filled.dy[i], std::cos(30 * kDeg),
                                           std::sin(30 * kDeg)));
      EXPECT_EQ(filled.confidence[i], field.confidence[i]);
    }
  }
  std::printf("constant field: worst filled error %.4f deg\n", worst / kDeg);
  EXPECT_LT(worst, 2 * kDeg);
}

TEST(DiffuseDirections, RotatingFieldFillsAHoleSmoothly) {
  const int size = 96;
  Rng rng(3);
  auto angle_at = [](int u, int v) { return 0.02 * u + 0.01 * v; };  // rad, rotates by ~2.9°/px
  const DirectionField field = FieldWithHole(size, 48, 48, 16, rng, angle_at);
  const DirectionField filled = DiffuseDirections(DiffuseOptions(), field, {});
  double worst_truth = 0, worst_step = 0;
  for (int v = 1; v < size; ++v) {
    for (int u = 1; u < size; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      if (std::hypot(u - 48, v - 48) >= 16) {
        // Known pixels keep their direction exactly.
        EXPECT_EQ(filled.dx[i], field.dx[i]);
        continue;
      }
      const double phi = angle_at(u, v);
      worst_truth = std::max(
          worst_truth, AngleBetween(filled.dx[i], filled.dy[i], std::cos(phi), std::sin(phi)));
      worst_step = std::max(
          worst_step, AngleBetween(filled.dx[i], filled.dy[i], filled.dx[i - 1], filled.dy[i - 1]));
      worst_step = std::max(worst_step, AngleBetween(filled.dx[i], filled.dy[i],
                                                     filled.dx[i - size], filled.dy[i - size]));
    }
  }
  std::printf(
      "rotating field: worst filled error %.3f deg, worst neighbour step %.3f deg "
      "(true step <= 1.15 deg)\n",
      worst_truth / kDeg, worst_step / kDeg);
  EXPECT_LT(worst_truth, 5 * kDeg);
  EXPECT_LT(worst_step, 2.5 * kDeg);
}

TEST(DiffuseDirections, NoKnownPixelLeavesTheFieldAsIs) {
  DirectionField field = ConstantDirectionField(8, 8, 1, 0);  // confidence 0 everywhere
  const DirectionField out = DiffuseDirections(DiffuseOptions(), field, {});
  EXPECT_EQ(out.dx, field.dx);
  DiffuseOptions bad;
  bad.min_confidence = 2;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  EXPECT_THROW(DiffuseDirections(DiffuseOptions(), field, std::vector<uint8_t>(3)),
               InvalidArgument);
}

TEST(EncodeMaps, RoundTripMaskAndDepth) {
  const int w = 20, h = 16;
  Rng rng(4);
  DirectionField field(w, h);
  std::vector<uint8_t> mask(w * h);
  std::vector<float> depth(w * h);
  for (int i = 0; i < w * h; ++i) {
    const double phi = rng.Uniform(0, 2 * kPi);
    field.dx[i] = static_cast<float>(std::cos(phi));
    field.dy[i] = static_cast<float>(std::sin(phi));
    field.confidence[i] = static_cast<float>(rng.Uniform());
    mask[i] = rng.Bernoulli(0.6) ? 1 : 0;
    depth[i] = static_cast<float>(rng.Uniform());
  }
  const Maps maps = EncodeMaps(field, mask, depth);
  ASSERT_EQ(maps.channels, 4);
  ASSERT_EQ(maps.height, h);
  ASSERT_EQ(maps.width, w);
  std::vector<uint8_t> decoded_mask;
  const DirectionField back = DecodeMaps(maps, &decoded_mask);
  EXPECT_EQ(decoded_mask, mask);
  for (int i = 0; i < w * h; ++i) {
    const int u = i % w, v = i / w;
    EXPECT_EQ(maps.at(3, v, u), depth[i]);
    if (!mask[i]) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(maps.at(c, v, u), 0.0f);
      continue;
    }
    EXPECT_NEAR(maps.at(0, v, u), (field.dx[i] + 1) / 2, 1e-6);
    EXPECT_NEAR(maps.at(1, v, u), (field.dy[i] + 1) / 2, 1e-6);
    EXPECT_NEAR(back.dx[i], field.dx[i], 1e-5);
    EXPECT_NEAR(back.dy[i], field.dy[i], 1e-5);
    EXPECT_EQ(back.confidence[i], field.confidence[i]);
  }
  EXPECT_THROW(EncodeMaps(field, mask, std::vector<float>(5)), InvalidArgument);
}

TEST(EncodeMaps, StrandGrowingDownTheImageHasGreenBelowHalf) {
  // A vertical strand (rows going down) drawn as bright columns; its growth direction points down
  // the image (reference: towards increasing rows = (0, −1) in y-up axes).
  const int size = 64;
  std::vector<float> grey(size * size, 0.1f);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double d = std::fmod(u + 0.5, 5.0) - 2.5;
      grey[v * size + u] = static_cast<float>(0.1 + 0.9 * std::exp(-d * d / 1.0));
    }
  }
  const OrientationField field = EstimateOrientation(OrientOptions(), size, size, grey);
  const DirectionField down = ResolveAmbiguity(field, ConstantDirectionField(size, size, 0, -1));
  const Maps maps = EncodeMaps(down, std::vector<uint8_t>(size * size, 1));
  int confident = 0;
  for (int v = 16; v < 48; ++v) {
    for (int u = 16; u < 48; ++u) {
      if (maps.at(2, v, u) < 0.5f) continue;
      ++confident;
      EXPECT_LT(maps.at(1, v, u), 0.02f) << u << "," << v;          // dy ≈ −1 → G ≈ 0
      EXPECT_NEAR(maps.at(0, v, u), 0.5f, 0.03f) << u << "," << v;  // dx ≈ 0 → R ≈ 0.5
    }
  }
  EXPECT_GT(confident, 100);
}

TEST(ColorView, HueFollowsDirectionAndValueFollowsConfidence) {
  DirectionField field(3, 1);
  field.dx = {1, 0, -1};
  field.dy = {0, 1, 0};
  field.confidence = {1.0f, 0.5f, 1.0f};
  const Image image = DirectionColorView(field, {1, 1, 0});
  // Right → red at full value.
  EXPECT_NEAR(image.at(0, 0, 0), 1.0f, 1e-6);
  EXPECT_NEAR(image.at(0, 0, 1), 0.0f, 1e-6);
  EXPECT_NEAR(image.at(0, 0, 2), 0.0f, 1e-6);
  // Up → hue 90° (R = 0.5·V, G = V, B = 0) at value 0.5.
  EXPECT_NEAR(image.at(1, 0, 0), 0.25f, 1e-6);
  EXPECT_NEAR(image.at(1, 0, 1), 0.5f, 1e-6);
  EXPECT_NEAR(image.at(1, 0, 2), 0.0f, 1e-6);
  // Outside the mask: black.
  for (int c = 0; c < 3; ++c) EXPECT_EQ(image.at(2, 0, c), 0.0f);
  OrientationField undirected;
  undirected.width = 2;
  undirected.height = 1;
  undirected.angle = {0.0f, static_cast<float>(kPi / 2)};  // hue 0° and 180°
  undirected.confidence = {1.0f, 1.0f};
  const Image view = OrientationColorView(undirected, {}, true);
  EXPECT_NEAR(view.at(0, 0, 0), 1.0f, 1e-6);
  EXPECT_NEAR(view.at(1, 0, 0), 0.0f, 1e-6);
  EXPECT_NEAR(view.at(1, 0, 1), 1.0f, 1e-6);
  EXPECT_NEAR(view.at(1, 0, 2), 1.0f, 1e-6);
}

}  // namespace
}  // namespace hairgan
