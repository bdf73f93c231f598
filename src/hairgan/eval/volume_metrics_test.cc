#include "hairgan/eval/volume_metrics.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

void Set(Volume& v, int d, int h, int w, Eigen::Vector3f dir) {
  for (int c = 0; c < 3; ++c) v.at(c, d, h, w) = dir[c];
}

TEST(VolumeMetrics, KnownCounts) {
  Volume truth(3, 2, 4, 4), pred(3, 2, 4, 4);
  // Truth: 4 voxels pointing down (−y). Prediction: 3 of them (one reversed, one at 90°) + 2 extra.
  for (int w = 0; w < 4; ++w) Set(truth, 0, 0, w, {0, -1, 0});
  Set(pred, 0, 0, 0, {0, -1, 0});  // 0°
  Set(pred, 0, 0, 1, {0, 1, 0});   // 180° directed, 0° undirected
  Set(pred, 0, 0, 2, {1, 0, 0});   // 90°
  Set(pred, 1, 3, 3, {1, 0, 0});
  Set(pred, 1, 3, 2, {0.3f, 0, 0});  // ‖v‖ = 0.3 < 0.5: not occupied
  Set(pred, 1, 2, 2, {0, 0, 1});
  const VolumeMetrics m = CompareVolumes(pred, truth);
  EXPECT_EQ(m.true_voxels, 4);
  EXPECT_EQ(m.predicted_voxels, 5);
  EXPECT_EQ(m.both_voxels, 3);
  EXPECT_NEAR(m.iou, 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(m.precision, 3.0 / 5.0, 1e-12);
  EXPECT_NEAR(m.recall, 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(m.directed_angle_deg, (0 + 180 + 90) / 3.0, 1e-6);
  EXPECT_NEAR(m.undirected_angle_deg, (0 + 0 + 90) / 3.0, 1e-6);
}

TEST(VolumeMetrics, IdenticalAndEmptyAndMismatched) {
  Volume a(3, 3, 4, 4);
  Set(a, 1, 1, 1, Eigen::Vector3f(1, 1, 0).normalized());
  const VolumeMetrics same = CompareVolumes(a, a);
  EXPECT_DOUBLE_EQ(same.iou, 1.0);
  EXPECT_NEAR(same.directed_angle_deg, 0.0, 1e-3);
  const VolumeMetrics empty = CompareVolumes(Volume(3, 3, 4, 4), a);
  EXPECT_DOUBLE_EQ(empty.iou, 0.0);
  EXPECT_DOUBLE_EQ(empty.recall, 0.0);
  EXPECT_THROW(CompareVolumes(Volume(3, 3, 4, 4), Volume(3, 3, 4, 5)), InvalidArgument);
  const VolumeMetrics avg = AverageMetrics({same, empty});
  EXPECT_DOUBLE_EQ(avg.iou, 0.5);
}

}  // namespace
}  // namespace hairgan
