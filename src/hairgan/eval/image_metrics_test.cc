#include "hairgan/eval/image_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

TEST(CompareImages, KnownAnswer) {
  // 4 × 1 image: input hair at pixels 0, 1, 2; rendered hair at 1, 2, 3.
  const std::vector<uint8_t> m = {1, 1, 1, 0}, r = {0, 1, 1, 1};
  // Pixel 1: both (0, −1) → 0°. Pixel 2: input (1, 0), rendered (−1, 0) → directed 180°,
  // undirected 0°. Pixel 3 is outside the input mask.
  const std::vector<float> mdx = {0, 0, 1, 0}, mdy = {-1, -1, 0, 0};
  const std::vector<float> rdx = {0, 0, -1, 1}, rdy = {0, -1, 0, 0};
  const ImageMetrics a = CompareImages(m, mdx, mdy, r, rdx, rdy);
  EXPECT_EQ(a.input_pixels, 3);
  EXPECT_EQ(a.rendered_pixels, 3);
  EXPECT_EQ(a.both_pixels, 2);
  EXPECT_EQ(a.compared_pixels, 2);
  EXPECT_NEAR(a.silhouette_iou, 0.5, 1e-12);
  EXPECT_NEAR(a.precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(a.recall, 2.0 / 3, 1e-12);
  EXPECT_NEAR(a.directed_angle_deg, 90.0, 1e-9);
  EXPECT_NEAR(a.undirected_angle_deg, 0.0, 1e-9);
}

TEST(CompareImages, UndirectedAngleOfAQuarterTurn) {
  const std::vector<uint8_t> m = {1}, r = {1};
  const float c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);  // 30° and 120° (= −60° undirected)
  const ImageMetrics a = CompareImages(m, {c}, {s}, r, {-s}, {c});
  EXPECT_NEAR(a.directed_angle_deg, 90.0, 1e-4);
  EXPECT_NEAR(a.undirected_angle_deg, 90.0, 1e-4);
  const ImageMetrics b = CompareImages(m, {1}, {0}, r, {c}, {-s});
  EXPECT_NEAR(b.directed_angle_deg, 30.0, 1e-4);
  EXPECT_NEAR(b.undirected_angle_deg, 30.0, 1e-4);
}

TEST(CompareImages, EmptyAndMismatched) {
  const ImageMetrics e = CompareImages({0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0});
  EXPECT_EQ(e.silhouette_iou, 1.0);
  EXPECT_EQ(e.compared_pixels, 0);
  EXPECT_THROW(CompareImages({1}, {0}, {0}, {1, 0}, {0}, {0}), InvalidArgument);
}

TEST(CompareMasks, KnownAnswerAndEmpty) {
  const MaskMetrics m = CompareMasks({1, 1, 1, 0, 0}, {0, 1, 1, 1, 0});
  EXPECT_EQ(m.reference_pixels, 3);
  EXPECT_EQ(m.predicted_pixels, 3);
  EXPECT_EQ(m.both_pixels, 2);
  EXPECT_NEAR(m.iou, 0.5, 1e-12);
  EXPECT_NEAR(m.precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(m.recall, 2.0 / 3, 1e-12);
  const MaskMetrics none = CompareMasks({1, 1, 0, 0}, {0, 0, 0, 0});  // nothing predicted
  EXPECT_EQ(none.iou, 0.0);
  EXPECT_EQ(none.precision, 1.0);
  EXPECT_EQ(none.recall, 0.0);
  EXPECT_EQ(CompareMasks({0, 0}, {0, 0}).iou, 1.0);
  EXPECT_THROW(CompareMasks({1}, {1, 0}), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
