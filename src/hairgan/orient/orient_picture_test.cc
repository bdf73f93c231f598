#include "hairgan/orient/orient_picture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/scratch_folder.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/orient/test_images.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTheta = 80 * kPi / 180;  // the stripes' orientation, near vertical

// A 128 × 96 picture of stripes at 80° (period 4.5 px, light noise) with an elliptic hair mask, a
// reference picture "grows up" on the left half only, and a depth ramp, written as PNG files.
constexpr int kW = 128, kH = 96;
OrientPictureFiles WritePictures(const testing::ScratchFolder& dir, int64_t* mask_pixels) {
  Rng rng(5);
  const std::vector<float> grey = testing_images::Grating(kW, kTheta, 4.5, 0.05, rng);
  Image picture(kW, kH, 3), mask(kW, kH, 1), reference(kW, kH, 3), depth(kW, kH, 1);
  *mask_pixels = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const float g = std::clamp(grey[static_cast<size_t>(v) * kW + u], 0.0f, 1.0f);
      for (int c = 0; c < 3; ++c) picture.at(u, v, c) = g;
      const bool hair = std::pow((u - 64) / 36.0, 2) + std::pow((v - 48) / 24.0, 2) < 1;
      mask.at(u, v) = hair ? 1.0f : 0.0f;
      *mask_pixels += hair;
      if (u < kW / 2) {  // R = (0 + 1)/2, G = (1 + 1)/2: up
        reference.at(u, v, 0) = 128 / 255.0f;
        reference.at(u, v, 1) = 1.0f;
      }
      depth.at(u, v) = (2 * u) / 255.0f;
    }
  }
  WritePng(dir / "picture.png", picture);
  WritePng(dir / "mask.png", mask);
  WritePng(dir / "reference.png", reference);
  WritePng(dir / "depth.png", depth);
  OrientPictureFiles files;
  files.image = dir / "picture.png";
  files.mask = dir / "mask.png";
  return files;
}

TEST(OrientPicture, NearVerticalStripesGrowDownByDefaultAndFollowTheReference) {
  const testing::ScratchFolder dir("orient_picture");
  int64_t mask_pixels = 0;
  OrientPictureFiles files = WritePictures(dir, &mask_pixels);
  OrientPictureOptions options;
  // Between the stripes the rectified Gabor response is weak and unreliable: diffuse over it, as
  // Orientation.GratingsAtTwentyAnglesAreFoundWithinTwoDegrees does.
  options.diffuse.min_confidence = 0.5;
  const OrientedPicture r = OrientPicture(options, files);
  ASSERT_EQ(r.width, kW);
  ASSERT_EQ(r.height, kH);
  EXPECT_EQ(r.hair_pixels, mask_pixels);
  EXPECT_GT(r.mean_confidence, 0.3);
  EXPECT_FALSE(r.has_depth);
  ASSERT_EQ(r.x.channels, 4);
  ASSERT_EQ(r.x.width, kW);
  int64_t down = 0, vertical = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const size_t i = static_cast<size_t>(v) * kW + u;
      EXPECT_EQ(r.x.at(3, v, u), 0.0f);  // no depth picture
      if (!r.mask[i]) {
        EXPECT_EQ(r.x.at(0, v, u), 0.0f);
        continue;
      }
      // Between the stripes the rectified Gabor response is weak; diffusion fills those pixels.
      vertical += UndirectedAngleDifference(std::atan2(r.directions.dy[i], r.directions.dx[i]),
                                            kTheta) < 5 * kPi / 180;
      down += r.directions.dy[i] < -0.95f;
      EXPECT_NEAR(r.x.at(1, v, u), (r.directions.dy[i] + 1) / 2, 1e-6);
    }
  }
  EXPECT_GT(vertical, 0.95 * mask_pixels);
  EXPECT_GT(down, 0.95 * mask_pixels);

  // The reference turns the left half up; the depth picture becomes channel 3 exactly.
  files.reference = dir / "reference.png";
  files.depth = dir / "depth.png";
  const OrientedPicture g = OrientPicture(options, files);
  EXPECT_TRUE(g.has_depth);
  int64_t left = 0, left_up = 0, right = 0, right_down = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      EXPECT_FLOAT_EQ(g.x.at(3, v, u), (2 * u) / 255.0f);
      const size_t i = static_cast<size_t>(v) * kW + u;
      if (!g.mask[i] || g.field.confidence[i] < 0.5f) continue;  // known pixels: not diffused
      if (u < kW / 2) {
        ++left;
        left_up += g.directions.dy[i] > 0.95f;
      } else {
        ++right;
        right_down += g.directions.dy[i] < -0.95f;
      }
    }
  }
  EXPECT_GT(left_up, 0.95 * left);
  EXPECT_GT(right_down, 0.95 * right);
}

TEST(OrientPicture, WritesTheLabFilesViewsAndX) {
  const testing::ScratchFolder dir("orient_picture");
  int64_t mask_pixels = 0;
  OrientPictureFiles files = WritePictures(dir, &mask_pixels);
  const OrientedPicture r = OrientPicture(OrientPictureOptions(), files);
  const std::string out = dir / "out";
  EXPECT_EQ(WriteOrientedPicture(out, r),
            (std::vector<std::string>{"Ori.png", "Conf.png", "orientation_view.png",
                                      "orientation_raw_view.png", "x.npy"}));
  EXPECT_FALSE(fs::exists(out + "/Depth.png"));
  const NpyArray x = ReadNpy(out + "/x.npy");
  EXPECT_EQ(x.type, NpyType::kUint8);
  EXPECT_EQ(x.shape, (std::vector<int64_t>{4, kH, kW}));
  EXPECT_EQ(x.bytes, QuantizeMaps(r.x));
  // Ori.png (R, G) and Conf.png hold the same 8-bit values as x.npy's first three channels.
  const Image ori = ReadPng(out + "/Ori.png"), conf = ReadPng(out + "/Conf.png");
  ASSERT_EQ(ori.width, kW);
  ASSERT_EQ(conf.height, kH);
  const size_t n = static_cast<size_t>(kW) * kH;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const size_t i = static_cast<size_t>(v) * kW + u;
      ASSERT_EQ(std::lround(ori.at(u, v, 0) * 255), x.bytes[i]);
      ASSERT_EQ(std::lround(ori.at(u, v, 1) * 255), x.bytes[n + i]);
      ASSERT_EQ(std::lround(conf.at(u, v) * 255), x.bytes[2 * n + i]);
    }
  }
  EXPECT_EQ(ReadPng(out + "/orientation_view.png").width, kW);
}

TEST(OrientPicture, NamesTheFileAtFault) {
  const testing::ScratchFolder dir("orient_picture");
  int64_t mask_pixels = 0;
  OrientPictureFiles files = WritePictures(dir, &mask_pixels);
  WritePng(dir / "small.png", Image(10, 10, 1));
  OrientPictureFiles wrong = files;
  wrong.mask = dir / "small.png";
  try {
    OrientPicture(OrientPictureOptions(), wrong);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("small.png: size 10x10 differs from the image's 128x96"),
              std::string::npos)
        << e.what();
  }
  wrong = files;
  wrong.depth = dir / "small.png";
  EXPECT_THROW(OrientPicture(OrientPictureOptions(), wrong), InvalidArgument);
  wrong = files;
  wrong.image = dir / "none.png";
  EXPECT_THROW(OrientPicture(OrientPictureOptions(), wrong), IoError);
  std::ofstream(dir / "text.png") << "not a picture";
  wrong = files;
  wrong.image = dir / "text.png";
  EXPECT_THROW(OrientPicture(OrientPictureOptions(), wrong), FormatError);
  OrientPictureOptions bad;
  bad.diffuse.min_confidence = 2;
  EXPECT_THROW(OrientPicture(bad, files), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
