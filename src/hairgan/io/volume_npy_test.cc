#include "hairgan/io/volume_npy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"

namespace hairgan {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hairgan_volume_npy_test_" + name)).string();
}

TEST(VolumeNpy, Int8Quantisation) {
  const std::string path = TempPath("vol.npy");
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
  std::remove(path.c_str());
}

TEST(VolumeNpy, OtherShapesAndTypesAreRefusedNamingTheFile) {
  const std::string path = TempPath("bad.npy");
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
  std::remove(path.c_str());
  EXPECT_THROW(ReadVolumeNpy(path), IoError);
}

}  // namespace
}  // namespace hairgan
