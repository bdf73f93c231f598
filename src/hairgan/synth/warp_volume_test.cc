#include "hairgan/synth/warp_volume.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/bust/cranium_map.h"
#include "hairgan/core/model_space.h"

namespace hairgan {
namespace {

// Centroid of the occupied voxels whose centres satisfy `where`.
template <typename Where>
Eigen::Vector3d Centroid(const Volume& v, Where where, int* count) {
  const VoxelGrid grid(v.depth, v.height, v.width);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  *count = 0;
  for (int d = 0; d < v.depth; ++d)
    for (int h = 0; h < v.height; ++h)
      for (int w = 0; w < v.width; ++w)
        if (v.Occupied(d, h, w) && where(grid.VoxelCenter(d, h, w))) {
          sum += grid.VoxelCenter(d, h, w);
          ++*count;
        }
  return *count ? Eigen::Vector3d(sum / *count) : sum;
}

TEST(WarpVolume, HairAboveTheEarsMovesWithTheCranium) {
  // Two slabs of hair growing down (−y), one over the top (y > 1.85 m) and one at the jaw
  // (y < 1.70 m), both beside the head at x ≈ 0.1 m: with the cranium moved 2 cm and narrowed to
  // 0.9, the top slab moves to 0.9·x + 0.02 and the jaw slab stays.
  const VoxelGrid grid(48, 64, 64);
  Volume v(3, 48, 64, 64);
  for (int d = 0; d < 48; ++d)
    for (int h = 0; h < 64; ++h)
      for (int w = 0; w < 64; ++w) {
        const Eigen::Vector3d c = grid.VoxelCenter(d, h, w);
        if (std::abs(c.x() - 0.1) < 0.02 && std::abs(c.z()) < 0.03 &&
            (c.y() > 1.85 || c.y() < 1.70))
          v.at(1, d, h, w) = -1;
      }
  BustOptions fitted;
  fitted.cranium_width_scale = 0.9;
  fitted.cranium_shift_x = 0.02;
  const Volume out = WarpVolumeToCranium(v, Eigen::Isometry3d::Identity(), fitted);
  auto top = [](const Eigen::Vector3d& p) { return p.y() > 1.83; };
  auto jaw = [](const Eigen::Vector3d& p) { return p.y() < 1.72; };
  int n_in = 0, n_out = 0;
  const Eigen::Vector3d top_in = Centroid(v, top, &n_in), top_out = Centroid(out, top, &n_out);
  std::printf("top slab: x %.4f -> %.4f m (%d -> %d voxels)\n", top_in.x(), top_out.x(), n_in,
              n_out);
  EXPECT_NEAR(top_out.x(), 0.9 * top_in.x() + 0.02, 0.5 * grid.step());
  EXPECT_NEAR(n_out, n_in, 0.2 * n_in);
  const Eigen::Vector3d jaw_in = Centroid(v, jaw, &n_in), jaw_out = Centroid(out, jaw, &n_out);
  EXPECT_NEAR(jaw_out.x(), jaw_in.x(), 1e-3);
  EXPECT_EQ(n_out, n_in);
  // The vectors keep their sampled length (occupancy) and turn with the map: down the top slab
  // they stay down (J leaves y alone above the blend); in the blend the map shears x along y.
  for (int d = 0; d < 48; ++d)
    for (int h = 0; h < 64; ++h)
      for (int w = 0; w < 64; ++w) {
        const Eigen::Vector3f u = out.Vector(d, h, w);
        if (u.norm() < 0.5f || grid.VoxelCenter(d, h, w).y() < 1.85) continue;
        ASSERT_LE(u.norm(), 1.0f + 1e-4f);  // a slab edge samples part empty voxels
        ASSERT_NEAR(u.normalized().y(), -1.0f, 1e-4f);
      }
  Eigen::Matrix3d jacobian;
  CraniumFitMap(fitted, {0.1, 1.785, 0}, &jacobian);
  EXPECT_GT(std::abs(jacobian(0, 1)), 0.1);  // the shear in the blend: x + c(y) grows with y
  // The identity map changes nothing.
  EXPECT_EQ(WarpVolumeToCranium(v, Eigen::Isometry3d::Identity(), BustOptions{}).data, v.data);
}

}  // namespace
}  // namespace hairgan
