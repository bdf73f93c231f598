#include "hairgan/io/maps_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/scratch_folder.h"
#include "hairgan/io/png.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

// [C, H, W] maps whose values sweep [−0.2, 1.2] (clamped when written).
Maps Sweep(int c, int h, int w) {
  Maps maps(c, h, w);
  for (size_t i = 0; i < maps.data.size(); ++i)
    maps.data[i] = -0.2f + 1.4f * static_cast<float>(i) / (maps.data.size() - 1);
  return maps;
}

TEST(MapsIo, WritesUint8AndReadsItBackWithinHalfAStep) {
  const testing::ScratchFolder dir("maps_io");
  const Maps x = Sweep(4, 6, 6);
  WriteMapsNpy(dir / "x.npy", x);
  const NpyArray raw = ReadNpy(dir / "x.npy");
  EXPECT_EQ(raw.type, NpyType::kUint8);
  EXPECT_EQ(raw.shape, (std::vector<int64_t>{4, 6, 6}));
  EXPECT_EQ(raw.bytes.front(), 0);   // −0.2 clamps to 0
  EXPECT_EQ(raw.bytes.back(), 255);  // 1.2 clamps to 1
  EXPECT_EQ(raw.bytes, QuantizeMaps(x));
  const Maps back = ReadMapsNpy(dir / "x.npy");
  ASSERT_EQ(back.channels, 4);
  ASSERT_EQ(back.height, 6);
  ASSERT_EQ(back.width, 6);
  for (size_t i = 0; i < x.data.size(); ++i) {
    const float want = std::clamp(x.data[i], 0.0f, 1.0f);
    EXPECT_NEAR(back.data[i], want, 0.5f / 255 + 1e-6f) << i;
    EXPECT_FLOAT_EQ(back.data[i] * 255, std::round(back.data[i] * 255)) << i;  // on the 8-bit grid
  }
  // Writing what was read gives the same bytes again.
  WriteMapsNpy(dir / "again.npy", back);
  EXPECT_EQ(ReadNpy(dir / "again.npy").bytes, raw.bytes);
}

TEST(MapsIo, ReadsFloat32AsStoredAndRefusesInt8AndWrongShapes) {
  const testing::ScratchFolder dir("maps_io");
  const Maps x = Sweep(4, 3, 3);
  WriteNpy(dir / "f.npy", {4, 3, 3}, x.data.data());
  EXPECT_EQ(ReadMapsNpy(dir / "f.npy").data, x.data);  // not clamped, not quantised
  const std::vector<int8_t> bytes(36, 5);
  WriteNpy(dir / "i8.npy", {4, 3, 3}, bytes.data());
  EXPECT_THROW(ReadMapsNpy(dir / "i8.npy"), FormatError);
  WriteNpy(dir / "c3.npy", {3, 3, 3}, x.data.data());
  EXPECT_THROW(ReadMapsNpy(dir / "c3.npy"), FormatError);  // X has 4 channels
  EXPECT_EQ(ReadMapsNpy(dir / "c3.npy", 3).channels, 3);   // when 3 are asked for
  EXPECT_EQ(ReadMapsNpy(dir / "c3.npy", 0).channels, 3);   // any C
  WriteNpy(dir / "wide.npy", {4, 3, 2}, x.data.data());
  EXPECT_THROW(ReadMapsNpy(dir / "wide.npy"), FormatError);  // not square
  EXPECT_EQ(ReadMapsNpy(dir / "wide.npy", 0).width, 2);
  WriteNpy(dir / "flat.npy", {36}, x.data.data());
  EXPECT_THROW(ReadMapsNpy(dir / "flat.npy", 0), FormatError);  // not [C, H, W]
  try {
    ReadMapsNpy(dir / "i8.npy");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("i8.npy"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadMapsNpy(dir / "none.npy"), IoError);
  EXPECT_THROW(ReadMapsNpy(dir.path.string()), IoError);  // a folder
}

TEST(MapsIo, OrientationPngsGiveTheThreeChannelsAsStored) {
  const testing::ScratchFolder dir("maps_io");
  Image ori(5, 5, 3), conf(5, 5, 1);
  for (int v = 0; v < 5; ++v) {
    for (int u = 0; u < 5; ++u) {
      ori.at(u, v, 0) = (10 * u + v) / 255.0f;
      ori.at(u, v, 1) = (200 - 7 * v) / 255.0f;
      conf.at(u, v) = (3 * u * v) / 255.0f;
    }
  }
  WritePng(dir / "Ori.png", ori);
  WritePng(dir / "Conf.png", conf);
  const Maps maps = ReadOrientationPngs(dir.path.string());
  ASSERT_EQ(maps.channels, 3);
  ASSERT_EQ(maps.width, 5);
  EXPECT_FLOAT_EQ(maps.at(0, 2, 4), 42 / 255.0f);
  EXPECT_FLOAT_EQ(maps.at(1, 3, 1), 179 / 255.0f);
  EXPECT_FLOAT_EQ(maps.at(2, 4, 3), 36 / 255.0f);
  // Errors: a Conf.png of another size, a non-square pair, a missing file, not a folder.
  WritePng(dir / "Conf.png", Image(4, 4, 1));
  EXPECT_THROW(ReadOrientationPngs(dir.path.string()), FormatError);
  WritePng(dir / "Ori.png", Image(5, 4, 3));
  WritePng(dir / "Conf.png", Image(5, 4, 1));
  EXPECT_THROW(ReadOrientationPngs(dir.path.string()), FormatError);
  fs::remove(dir / "Conf.png");
  EXPECT_THROW(ReadOrientationPngs(dir.path.string()), InvalidArgument);
  EXPECT_THROW(ReadOrientationPngs(dir / "Ori.png"), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
