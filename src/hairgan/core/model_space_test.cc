#include "hairgan/core/model_space.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

TEST(ModelBox, MatchesDesignNumbers) {
  const Eigen::Vector3d lo = ModelBox::Origin(), hi = ModelBox::Max();
  EXPECT_NEAR(lo.x(), -0.3700, 1e-4);
  EXPECT_NEAR(hi.x(), 0.3560, 1e-4);
  EXPECT_NEAR(lo.y(), 1.2235, 1e-4);
  EXPECT_NEAR(hi.y(), 1.9495, 1e-4);
  EXPECT_NEAR(lo.z(), -0.2610, 1e-4);
  EXPECT_NEAR(hi.z(), 0.2835, 1e-4);
}

TEST(Presets, SizesAndChannels) {
  const Preset& paper = GetPreset("paper");
  EXPECT_EQ(paper.image_size, 1024);
  EXPECT_EQ(paper.depth, 96);
  EXPECT_EQ(paper.height, 128);
  EXPECT_EQ(paper.Channels(256), 256);
  const Preset& cpu = GetPreset("cpu");
  EXPECT_EQ(cpu.image_size, 512);
  EXPECT_EQ(cpu.depth, 48);
  EXPECT_EQ(cpu.width, 64);
  EXPECT_NEAR(cpu.voxel_size, 0.01134388, 1e-7);
  EXPECT_EQ(cpu.Channels(256), 64);
  const Preset& tiny = GetPreset("tiny");
  EXPECT_EQ(tiny.image_size, 128);
  EXPECT_EQ(tiny.depth, 12);
  EXPECT_EQ(tiny.Channels(8), 1);
  EXPECT_EQ(tiny.Channels(4), 1);  // rounded, at least 1
  EXPECT_EQ(tiny.Channels(256), 16);
  EXPECT_THROW(GetPreset("huge"), InvalidArgument);
  // Every preset covers the same box: S / 8 == H and H · voxel == box height.
  for (const std::string& name : PresetNames()) {
    const Preset& p = GetPreset(name);
    EXPECT_EQ(p.image_size / 8, p.height) << name;
    EXPECT_NEAR(p.height * p.voxel_size, ModelBox::Size().y(), 1e-9) << name;
  }
}

TEST(VoxelGrid, CornersOfTheBox) {
  const VoxelGrid grid(GetPreset("paper"));
  // The min corner (x_min, y_min, z_min) is (col 0, row H, dep D).
  const Eigen::Vector3d c0 = grid.PointToVoxel(ModelBox::Origin());
  EXPECT_NEAR(c0.x(), 0, 1e-9);
  EXPECT_NEAR(c0.y(), 128, 1e-9);
  EXPECT_NEAR(c0.z(), 96, 1e-9);
  // The max corner is (col W, row 0, dep 0): top, right, nearest the camera.
  const Eigen::Vector3d c1 = grid.PointToVoxel(ModelBox::Max());
  EXPECT_NEAR(c1.x(), 128, 1e-9);
  EXPECT_NEAR(c1.y(), 0, 1e-9);
  EXPECT_NEAR(c1.z(), 0, 1e-9);
  // Voxel (0, 0, 0) is at the top-left-front corner.
  const Eigen::Vector3d v = grid.VoxelCenter(0, 0, 0);
  EXPECT_NEAR(v.x(), -0.3700396 + 0.5 * 0.00567194, 1e-9);
  EXPECT_NEAR(v.y(), ModelBox::Max().y() - 0.5 * 0.00567194, 1e-9);
  EXPECT_NEAR(v.z(), ModelBox::Max().z() - 0.5 * 0.00567194, 1e-9);
  int d, h, w;
  ASSERT_TRUE(grid.PointToIndex(v, &d, &h, &w));
  EXPECT_EQ(d, 0);
  EXPECT_EQ(h, 0);
  EXPECT_EQ(w, 0);
  EXPECT_FALSE(grid.PointToIndex(ModelBox::Max() + Eigen::Vector3d(0.01, 0, 0), &d, &h, &w));
}

TEST(VoxelGrid, PointVoxelPointRoundTripAtEveryPreset) {
  for (const std::string& name : PresetNames()) {
    const VoxelGrid grid(GetPreset(name));
    for (int d : {0, grid.depth() / 2, grid.depth() - 1}) {
      for (int h : {0, grid.height() - 1}) {
        for (int w : {0, 3, grid.width() - 1}) {
          int dd, hh, ww;
          ASSERT_TRUE(grid.PointToIndex(grid.VoxelCenter(d, h, w), &dd, &hh, &ww));
          EXPECT_EQ(d, dd);
          EXPECT_EQ(h, hh);
          EXPECT_EQ(w, ww);
        }
      }
    }
    const Eigen::Vector3d p(0.05, 1.7, -0.03);
    EXPECT_LT((grid.VoxelToPoint(grid.PointToVoxel(p)) - p).norm(), 1e-12) << name;
  }
}

TEST(ImageCamera, PixelsCoverTheBoxFront) {
  const ImageCamera cam(1024);
  EXPECT_NEAR(cam.pixel_size(), 0.00567194 / 8, 1e-12);
  // Pixel (0, 0) centre: half a pixel in from the top-left corner (x_min, y_max).
  const Eigen::Vector2d p00 = cam.PixelCenter(0, 0);
  EXPECT_NEAR(p00.x(), -0.3700396 + 0.5 * cam.pixel_size(), 1e-12);
  EXPECT_NEAR(p00.y(), ModelBox::Max().y() - 0.5 * cam.pixel_size(), 1e-12);
  // The bottom-right corner of the box front maps to (S, S).
  const Eigen::Vector2d uv =
      cam.PointToPixel(Eigen::Vector3d(ModelBox::Max().x(), ModelBox::Origin().y(), 0));
  EXPECT_NEAR(uv.x(), 1024, 1e-9);
  EXPECT_NEAR(uv.y(), 1024, 1e-9);
  // 8 pixels per paper voxel.
  const VoxelGrid grid(GetPreset("paper"));
  const Eigen::Vector3d c = grid.VoxelCenter(10, 20, 30);
  const Eigen::Vector2d px = cam.PointToPixel(c);
  EXPECT_NEAR(px.x(), 30.5 * 8, 1e-9);
  EXPECT_NEAR(px.y(), 20.5 * 8, 1e-9);
  const Eigen::Vector2d back = cam.PixelToPoint(px);
  EXPECT_NEAR(back.x(), c.x(), 1e-12);
  EXPECT_NEAR(back.y(), c.y(), 1e-12);
}

}  // namespace
}  // namespace hairgan
