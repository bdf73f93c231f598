#include "hairgan/orient/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"
#include "hairgan/orient/direction.h"
#include "hairgan/orient/test_images.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TEST(GaborKernel, StripesRunAlongTheOrientation) {
  OrientOptions options;
  const int k = options.kernel_size, half = k / 2;
  for (double theta : {0.0, 30 * kDeg, 90 * kDeg, 135 * kDeg}) {
    const std::vector<float> taps = GaborKernel(options, theta);
    // Along the line through the centre in direction θ (y up → row = half − y) the cosine phase is
    // 0, so the taps follow the positive Gaussian envelope; one wavelength/2 across, they are < 0.
    for (int step = -2; step <= 2; ++step) {
      const int col = half + static_cast<int>(std::lround(step * std::cos(theta)));
      const int row = half - static_cast<int>(std::lround(step * std::sin(theta)));
      EXPECT_GT(taps[row * k + col], 0.2f) << theta / kDeg << " step " << step;
    }
    const int col = half + static_cast<int>(std::lround(2 * -std::sin(theta)));
    const int row = half - static_cast<int>(std::lround(2 * std::cos(theta)));
    EXPECT_LT(taps[row * k + col], -0.2f) << theta / kDeg;
  }
}

// Per angle: the mean undirected error over the confident pixels (confidence >= 0.5: the bright
// stripes; in the dark valleys all clamped responses are 0, confidence is 0 and the angle is
// arbitrary), and over EVERY interior pixel after the valleys are filled by DiffuseDirections, as
// the pipeline does.
TEST(Orientation, GratingsAtTwentyAnglesAreFoundWithinTwoDegrees) {
  OrientOptions options;
  DiffuseOptions diffuse;
  diffuse.min_confidence = 0.5;
  Rng rng(7);
  const int size = 128, border = 20;
  double confident_total = 0, filled_total = 0, worst = 0;
  for (int k = 0; k < 20; ++k) {
    const double theta = (k * 9.0 + 1.3) * kDeg;
    const std::vector<float> grey = testing_images::Grating(size, theta, 4.5, 0.08, rng);
    const OrientationField field = EstimateOrientation(options, size, size, grey);
    const DirectionField filled = DiffuseDirections(
        diffuse, ResolveAmbiguity(field, ConstantDirectionField(size, size, 0, -1)), {});
    double confident_error = 0, filled_error = 0;
    int confident = 0, all = 0;
    for (int v = border; v < size - border; ++v) {
      for (int u = border; u < size - border; ++u) {
        const size_t i = static_cast<size_t>(v) * size + u;
        ++all;
        filled_error += UndirectedAngleDifference(std::atan2(filled.dy[i], filled.dx[i]), theta);
        if (field.confidence[i] < 0.5f) continue;
        confident_error += UndirectedAngleDifference(field.angle[i], theta);
        ++confident;
      }
    }
    ASSERT_GT(confident, all / 5) << "angle " << theta / kDeg;
    const double mean = confident_error / confident / kDeg;
    confident_total += mean;
    filled_total += filled_error / all / kDeg;
    worst = std::max(worst, mean);
    EXPECT_LT(filled_error / all / kDeg, 2.0) << "angle " << theta / kDeg;
  }
  std::printf(
      "gratings, 20 angles: mean undirected error %.3f deg on confident pixels (worst angle "
      "%.3f), %.3f deg on all pixels after diffusion\n",
      confident_total / 20, worst, filled_total / 20);
  EXPECT_LT(confident_total / 20, 2.0);
  EXPECT_LT(worst, 3.0);
  EXPECT_LT(filled_total / 20, 2.0);
}

// Share of the pixels at least `border` from the edge of a size² field whose confidence is ≥ 0.5,
// and the mean undirected error (degrees) of those against `theta`.
struct ConfidentAccuracy {
  double share = 0, mean_error_deg = 0;
};

ConfidentAccuracy AccuracyOnConfidentPixels(const OrientationField& field, int size, int border,
                                            double theta) {
  double error = 0;
  int confident = 0, all = 0;
  for (int v = border; v < size - border; ++v) {
    for (int u = border; u < size - border; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      ++all;
      if (field.confidence[i] < 0.5f) continue;
      error += UndirectedAngleDifference(field.angle[i], theta);
      ++confident;
    }
  }
  return {double(confident) / all, error / std::max(1, confident) / kDeg};
}

TEST(Orientation, UnweightedErrorOnConfidentGratingPixelsIsSmall) {
  OrientOptions options;
  Rng rng(8);
  const int size = 128, border = 20;
  const double theta = 63.7 * kDeg;
  const std::vector<float> grey = testing_images::Grating(size, theta, 4.5, 0.08, rng);
  const OrientationField field = EstimateOrientation(options, size, size, grey);
  const ConfidentAccuracy a = AccuracyOnConfidentPixels(field, size, border, theta);
  std::printf("grating 63.7 deg: %.3f of the pixels with confidence >= 0.5, mean error %.3f deg\n",
              a.share, a.mean_error_deg);
  EXPECT_GT(a.share, 0.25);
  EXPECT_LT(a.mean_error_deg, 2.0);
}

TEST(Orientation, ConfidenceIsHigherOnGratingThanOnWhiteNoise) {
  // Left half a noisy grating, right half white noise, in one image (same normalisation).
  OrientOptions options;
  Rng rng(11);
  const int size = 128;
  std::vector<float> grey = testing_images::Grating(size, 40 * kDeg, 4.5, 0.08, rng);
  for (int v = 0; v < size; ++v) {
    for (int u = size / 2; u < size; ++u) grey[v * size + u] = static_cast<float>(rng.Uniform());
  }
  const OrientationField field = EstimateOrientation(options, size, size, grey);
  double grating = 0, noise = 0, high_grating = 0, high_noise = 0;
  int n_grating = 0, n_noise = 0;
  for (int v = 16; v < size - 16; ++v) {
    for (int u = 16; u < size / 2 - 16; ++u, ++n_grating) {
      grating += field.confidence[v * size + u];
      high_grating += field.confidence[v * size + u] >= 0.8f;
    }
    for (int u = size / 2 + 16; u < size - 16; ++u, ++n_noise) {
      noise += field.confidence[v * size + u];
      high_noise += field.confidence[v * size + u] >= 0.8f;
    }
  }
  grating /= n_grating;
  noise /= n_noise;
  std::printf(
      "confidence: mean grating %.3f, white noise %.3f; share >= 0.8: grating %.3f, noise "
      "%.3f\n",
      grating, noise, high_grating / n_grating, high_noise / n_noise);
  EXPECT_GT(grating, 0.3);
  EXPECT_GT(grating, 3 * noise);
  EXPECT_GT(high_grating / n_grating, 0.25);
  EXPECT_GT(high_grating, 4 * high_noise);
}

TEST(Orientation, SyntheticStrandsAreFollowedWithinFiveDegrees) {
  OrientOptions options;
  Rng rng(3);
  const int size = 256;
  testing_images::StrandImage strands = testing_images::ConcentricStrands(size, rng);
  const OrientationField field =
      EstimateOrientation(options, size, size, strands.grey, strands.mask);
  int confident = 0, good = 0;
  double error_sum = 0;
  for (size_t i = 0; i < strands.grey.size(); ++i) {
    if (!strands.mask[i] || field.confidence[i] < 0.5f) continue;
    const double error = UndirectedAngleDifference(field.angle[i], strands.angle[i]);
    ++confident;
    error_sum += error;
    if (error < 5 * kDeg) ++good;
  }
  int mask_pixels = 0;
  for (uint8_t m : strands.mask) mask_pixels += m != 0;
  std::printf(
      "strands: %d of %d mask pixels confident (>= 0.5), %.1f%% within 5 deg, mean %.2f deg\n",
      confident, mask_pixels, 100.0 * good / confident, error_sum / confident / kDeg);
  EXPECT_GT(confident, mask_pixels / 4);
  EXPECT_GE(good, 0.9 * confident);
}

// One pass over a grating: the rectified even response max(0, even ⋆ I) is 0 a quarter period
// beside each ridge, so its confidence is striped; the quadrature energy is not.
TEST(Orientation, QuadratureEnergyIsConfidentAcrossTheWholeGrating) {
  Rng rng(12);
  const int size = 128, border = 20;
  const double theta = 37.1 * kDeg;
  const std::vector<float> grey = testing_images::Grating(size, theta, 4.5, 0.08, rng);
  OrientOptions even;
  even.iterations = 1;
  OrientOptions quadrature = even;
  quadrature.quadrature = true;
  const ConfidentAccuracy a =
      AccuracyOnConfidentPixels(EstimateOrientation(even, size, size, grey), size, border, theta);
  const ConfidentAccuracy b = AccuracyOnConfidentPixels(
      EstimateOrientation(quadrature, size, size, grey), size, border, theta);
  std::printf(
      "grating 37.1 deg, 1 iteration: confident share %.3f (even) vs %.3f (quadrature), mean "
      "error %.3f vs %.3f deg\n",
      a.share, b.share, a.mean_error_deg, b.mean_error_deg);
  EXPECT_LT(a.share, 0.8);
  EXPECT_GT(b.share, 0.95);
  EXPECT_LT(b.mean_error_deg, 1.0);
}

// Dark hair of low contrast (a horizontal grating, the left half: the mask) meets a bright uniform
// region (skin) along a vertical outline. Without filling, the outline's own edge response wins on
// about half of the hair pixels next to it; with mask_fill_sigma the region outside is the hair's
// local mean and they read the grating's 0°.
TEST(Orientation, FillingOutsideTheMaskRemovesTheOutlineResponse) {
  Rng rng(21);
  const int size = 128, edge = 64;
  std::vector<float> grey = testing_images::Grating(size, 0.0, 4.5, 0.05, rng);
  std::vector<uint8_t> mask(grey.size(), 0);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      float& g = grey[v * size + u];
      if (u < edge) {
        mask[v * size + u] = 1;
        g = 0.2f + 0.25f * (g - 0.5f);  // dark hair of low contrast: amplitude 0.1
      } else {
        g = 0.9f;
      }
    }
  }
  OrientOptions plain;
  plain.iterations = 1;
  plain.quadrature = true;
  OrientOptions filled = plain;
  filled.mask_fill_sigma = 4.0;
  auto near_edge_accuracy = [&](const OrientOptions& o) {
    const OrientationField f = EstimateOrientation(o, size, size, grey, mask);
    int total = 0, good = 0;
    for (int v = 16; v < size - 16; ++v) {
      for (int u = edge - 5; u < edge; ++u) {  // the 5 hair columns next to the outline
        ++total;
        good += UndirectedAngleDifference(f.angle[v * size + u], 0.0) < 5 * kDeg;
      }
    }
    return double(good) / total;
  };
  const double without = near_edge_accuracy(plain), with = near_edge_accuracy(filled);
  std::printf("hair next to a vertical outline: within 5 deg %.3f without fill, %.3f with\n",
              without, with);
  EXPECT_LT(without, 0.7);  // measured 0.52
  EXPECT_GT(with, 0.95);
}

TEST(Orientation, QuadratureLowRankBankAgreesWithTheExactKernels) {
  Rng rng(13);
  const int size = 160;
  const testing_images::StrandImage strands = testing_images::ConcentricStrands(size, rng);
  OrientOptions exact;
  exact.quadrature = true;
  exact.iterations = 1;
  exact.basis_tolerance = 0;
  exact.tile_size = 180;
  OrientOptions low_rank = exact;
  low_rank.basis_tolerance = OrientOptions().basis_tolerance;
  low_rank.tile_size = 64;
  const OrientationField a = EstimateOrientation(exact, size, size, strands.grey);
  const OrientationField b = EstimateOrientation(low_rank, size, size, strands.grey);
  int confident = 0, differ = 0, confidence_differs = 0;
  double worst_confidence = 0;
  for (size_t i = 0; i < a.angle.size(); ++i) {
    const double d = std::fabs(a.confidence[i] - b.confidence[i]);
    worst_confidence = std::max(worst_confidence, d);
    confidence_differs += d > 0.002;
    if (!strands.mask[i] || a.confidence[i] < 0.3f) continue;
    ++confident;
    differ += UndirectedAngleDifference(a.angle[i], b.angle[i]) > 0.2 * kDeg;
  }
  std::printf(
      "quadrature, low rank and tiled: %d of %d confident pixels differ by > 0.2 deg; confidence "
      "differs by > 0.002 on %d pixels, at most by %.5f\n",
      differ, confident, confidence_differs, worst_confidence);
  EXPECT_GT(confident, 1000);
  EXPECT_LE(differ, confident / 200);
  // The truncated basis moves the energy of a few near-zero responses (measured: 0.014 at worst).
  EXPECT_LE(confidence_differs, static_cast<int>(a.angle.size()) / 1000);
  EXPECT_LT(worst_confidence, 0.03);
}

// Tiling (tile boundaries every 48 px vs one tile) and the low-rank basis (vs the exact kernels)
// must not change the result.
TEST(Orientation, TilingAndLowRankBasisAgreeWithTheExactSingleTileBank) {
  Rng rng(9);
  const int size = 160;
  const testing_images::StrandImage strands = testing_images::ConcentricStrands(size, rng);
  OrientOptions exact;
  exact.basis_tolerance = 0;
  exact.tile_size = 180;  // one tile (160 + 16 ≤ 180)
  OrientOptions tiled = exact;
  tiled.tile_size = 64;    // 48 valid pixels per tile: 4 × 4 tiles
  OrientOptions low_rank;  // defaults: automatic tiles, SVD basis
  const OrientationField a = EstimateOrientation(exact, size, size, strands.grey);
  for (const OrientOptions& options : {tiled, low_rank}) {
    const OrientationField b = EstimateOrientation(options, size, size, strands.grey);
    // Near-ties between two bins may flip under rounding; they must stay rare.
    double worst_confidence = 0;
    int confident = 0, differ = 0;
    double mean_difference = 0;
    for (size_t i = 0; i < a.angle.size(); ++i) {
      worst_confidence = std::max(
          worst_confidence, static_cast<double>(std::fabs(a.confidence[i] - b.confidence[i])));
      if (!strands.mask[i] || a.confidence[i] < 0.3f) continue;
      ++confident;
      const double d = UndirectedAngleDifference(a.angle[i], b.angle[i]);
      differ += d > 0.2 * kDeg;
      mean_difference += d;
    }
    mean_difference /= confident;
    std::printf(
        "tile %d, basis tolerance %g: %d of %d confident pixels differ by > 0.2 deg, mean "
        "difference %.4f deg, worst confidence difference %.5f\n",
        options.tile_size, options.basis_tolerance, differ, confident, mean_difference / kDeg,
        worst_confidence);
    EXPECT_LE(differ, confident / 200);
    EXPECT_LT(mean_difference, 0.05 * kDeg);
    EXPECT_LT(worst_confidence, 0.01);
  }
}

// Skipping the tiles far from a small mask must not change the result inside it.
TEST(Orientation, RestrictingToTheMaskKeepsTheResultInsideIt) {
  Rng rng(5);
  const int size = 400;
  const testing_images::StrandImage strands = testing_images::ConcentricStrands(size, rng);
  std::vector<uint8_t> disc(strands.grey.size(), 0);
  int inside = 0;
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u)
      if (std::hypot(u - 100.0, v - 90.0) < 40) disc[v * size + u] = 1, ++inside;
  OrientOptions all;
  all.tile_size = 64;  // 48 valid pixels per tile: 9 × 9 tiles, most of them far from the disc
  all.restrict_to_mask = false;
  OrientOptions restricted = all;
  restricted.restrict_to_mask = true;
  const OrientationField a = EstimateOrientation(all, size, size, strands.grey, disc);
  const OrientationField b = EstimateOrientation(restricted, size, size, strands.grey, disc);
  double worst_confidence = 0;
  int differ = 0;
  for (size_t i = 0; i < disc.size(); ++i) {
    if (!disc[i]) continue;
    worst_confidence =
        std::max(worst_confidence, double(std::fabs(a.confidence[i] - b.confidence[i])));
    differ += UndirectedAngleDifference(a.angle[i], b.angle[i]) > 0.2 * kDeg;
  }
  EXPECT_LT(worst_confidence, 1e-4);
  EXPECT_LE(differ, inside / 200);
  // Far from the disc nothing was computed (the full run found the strands there).
  const size_t far = static_cast<size_t>(330) * size + 330;
  EXPECT_NE(a.angle[far], 0.0f);
  EXPECT_EQ(b.angle[far], 0.0f);
  EXPECT_EQ(b.confidence[far], 0.0f);
}

TEST(Orientation, MoreOrientationsWork) {
  OrientOptions options;
  options.orientations = 180;
  options.iterations = 1;
  Rng rng(5);
  const int size = 64;
  const double theta = 101.0 * kDeg;
  const std::vector<float> grey = testing_images::Grating(size, theta, 4.5, 0.02, rng);
  const OrientationField field = EstimateOrientation(options, size, size, grey);
  const size_t centre = static_cast<size_t>(size / 2) * size + size / 2;
  // The centre pixel may sit on a dark stripe; look at the brightest-confidence pixel near it.
  size_t best = centre;
  for (int dv = -2; dv <= 2; ++dv) {
    for (int du = -2; du <= 2; ++du) {
      const size_t i = centre + dv * size + du;
      if (field.confidence[i] > field.confidence[best]) best = i;
    }
  }
  EXPECT_LT(UndirectedAngleDifference(field.angle[best], theta), 1.5 * kDeg);
}

TEST(Orientation, OptionsAndInputsAreChecked) {
  OrientOptions bad;
  bad.kernel_size = 16;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = OrientOptions();
  bad.confidence_low = 0.5;
  bad.confidence_high = 0.4;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = OrientOptions();
  bad.mask_fill_sigma = -1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  std::vector<float> grey(100, 0.5f);
  EXPECT_THROW(EstimateOrientation(OrientOptions(), 10, 10, grey, std::vector<uint8_t>(99, 1)),
               InvalidArgument);
  EXPECT_THROW(EstimateOrientation(OrientOptions(), 10, 9, grey), InvalidArgument);
  // A flat image has no structure: zero confidence everywhere, no NaN.
  const OrientationField flat = EstimateOrientation(OrientOptions(), 10, 10, grey);
  for (float c : flat.confidence) EXPECT_EQ(c, 0.0f);
  for (float a : flat.angle) EXPECT_TRUE(a >= 0 && a < kPi);
}

TEST(Orientation, LuminanceUsesRgbWeights) {
  Image image(1, 1, 3);
  image.pixels = {1.0f, 0.0f, 0.0f};
  EXPECT_NEAR(Luminance(image)[0], 0.299f, 1e-6);
  Image grey(1, 1, 2);
  grey.pixels = {0.25f, 1.0f};
  EXPECT_NEAR(Luminance(grey)[0], 0.25f, 1e-6);
}

}  // namespace
}  // namespace hairgan
