#include "hairgan/photo/photo_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "hairgan/core/npy.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

// A hand-made 64 × 64 photo result: a grey ramp, a block of hair, X, GrabCut seeds.
PhotoResult HandMadeResult() {
  const int s = 64;
  PhotoResult r(Bust::Procedural());
  r.aligned = Image(s, s, 3);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      for (int c = 0; c < 3; ++c) r.aligned.at(u, v, c) = (u + v) / 128.0f;
  r.mask.assign(s * s, 0);
  for (int v = 10; v < 30; ++v)
    for (int u = 20; u < 44; ++u) r.mask[v * s + u] = 1;
  r.directions = DirectionField(s, s);
  r.x = Maps(4, s, s);
  for (size_t i = 0; i < r.x.data.size(); ++i) r.x.data[i] = (i % 256) / 255.0f;
  r.mask_seeds.size = s;
  r.mask_seeds.labels.assign(s * s, 0);
  for (int i = 0; i < s * s; ++i) r.mask_seeds.labels[i] = i % 4;
  return r;
}

TEST(PhotoFiles, WritesWhatThePhotoStageMade) {
  const fs::path dir =
      fs::temp_directory_path() / ("hairgan_photo_files_" + std::to_string(getpid()));
  fs::remove_all(dir);
  PhotoResult r = HandMadeResult();
  EXPECT_EQ(
      WritePhotoFiles(dir.string(), r),
      (std::vector<std::string>{"aligned.png", "mask.png", "overlay.png", "seeds.png", "x.npy"}));
  EXPECT_FALSE(fs::exists(dir / "person.png"));  // no matte was computed
  const Image mask = ReadPng((dir / "mask.png").string());
  ASSERT_EQ(mask.width, 64);
  EXPECT_EQ(mask.at(30, 20), 1.0f);
  EXPECT_EQ(mask.at(5, 5), 0.0f);
  EXPECT_EQ(ReadPngText((dir / "mask.png").string()).count("hairgan:mask-space"), 1u);
  const Image seeds = ReadPng((dir / "seeds.png").string());
  EXPECT_EQ(std::lround(seeds.pixels[0] * 255), 0);    // background
  EXPECT_EQ(std::lround(seeds.pixels[1] * 255), 255);  // hair
  EXPECT_EQ(std::lround(seeds.pixels[2] * 255), 84);   // probable background (0.33)
  EXPECT_EQ(std::lround(seeds.pixels[3] * 255), 171);  // probable hair (0.67)
  EXPECT_EQ(ReadNpy((dir / "x.npy").string()).bytes, QuantizeMaps(r.x));
  EXPECT_EQ(ReadPng((dir / "aligned.png").string()).pixels.size(), r.aligned.pixels.size());
  EXPECT_EQ(ReadPng((dir / "overlay.png").string()).width, 64);

  // With a person matte and a mask from a file (no seeds).
  r.person = Image(64, 64, 1, 1.0f);
  r.mask_seeds = {};
  EXPECT_EQ(
      WritePhotoFiles(dir.string(), r),
      (std::vector<std::string>{"aligned.png", "mask.png", "overlay.png", "person.png", "x.npy"}));
  EXPECT_EQ(ReadPng((dir / "person.png").string()).at(7, 7), 1.0f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hairgan
