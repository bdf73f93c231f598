#include "hairgan/io/volume_npy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/scratch_folder.h"

namespace hairgan {
namespace {

TEST(VolumeNpy, Int8Quantisation) {
  const testing::ScratchFolder dir("volume_npy");
  const std::string path = dir / "vol.npy";
  Volume v(3, 2, 4, 4);
  v.at(0, 1, 2, 3) = 1.0f;
  v.at(1, 1, 2, 3) = -0.5f;
  v.at(2, 0, 0, 0) = 0.7071f;
  WriteVolumeNpy(path, v, /*int8=*/true);
  const Volume r = ReadVolumeNpy(path);
  EXPECT_EQ(r.depth, 2);
  EXPECT_EQ(r.height, 4);
  EXPECT_FLOAT_EQ(r.at(0, 1, 2, 3), 1.0f);
  EXPECT_NEAR(r.at(1, 1, 2, 3), -0.5f, 0.5f / 127);
  EXPECT_NEAR(r.at(2, 0, 0, 0), 0.7071f, 0.5f / 127);
  EXPECT_EQ(r.at(0, 0, 0, 0), 0.0f);
}

TEST(VolumeNpy, OtherShapesAndTypesAreRefusedNamingTheFile) {
  const testing::ScratchFolder dir("volume_npy");
  const std::string path = dir / "bad.npy";
  const std::vector<float> three(3 * 2 * 2, 0.5f);
  WriteNpy(path, {3, 2, 2}, three.data());
  EXPECT_THROW(ReadVolumeNpy(path), FormatError);
  const std::vector<uint8_t> bytes(3 * 2 * 2 * 2, 1);
  WriteNpy(path, {3, 2, 2, 2}, bytes.data());
  try {
    ReadVolumeNpy(path);
    ADD_FAILURE() << "a uint8 volume was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::vector<float> nan(3 * 2 * 2 * 2, 0.0f);
  nan[5] = std::nanf("");
  WriteNpy(path, {3, 2, 2, 2}, nan.data());
  EXPECT_THROW(ReadVolumeNpy(path), FormatError);
  std::filesystem::remove(path);
  EXPECT_THROW(ReadVolumeNpy(path), IoError);
}

}  // namespace
}  // namespace hairgan
