#include "hairgan/orient/lab_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/orient/direction.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string TempFolder(const char* name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path);
  return path.string();
}

// X with a disk of hair (random directions and confidence) and a depth ramp.
Maps RandomMaps(int size, Rng& rng, double angle = -1) {
  DirectionField field(size, size);
  std::vector<uint8_t> mask(size * size);
  std::vector<float> depth(size * size);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      const double phi = angle >= 0 ? angle : rng.Uniform(0, 2 * kPi);
      field.dx[i] = static_cast<float>(std::cos(phi));
      field.dy[i] = static_cast<float>(std::sin(phi));
      field.confidence[i] = angle >= 0 ? 0.6f : static_cast<float>(rng.Uniform());
      mask[i] = std::hypot(u - size / 2.0, v - size / 2.0) < size / 3.0;
      depth[i] = static_cast<float>(v) / size;
    }
  }
  return EncodeMaps(field, mask, depth);
}

TEST(LabMaps, RoundTripAtFileSize) {
  Rng rng(1);
  const Maps maps = RandomMaps(64, rng);
  const std::string folder = TempFolder("hairgan_lab_roundtrip");
  WriteLabMaps(folder, maps);
  // Layout: Ori.png RGB with B = 0, Conf.png and Depth.png grey.
  const Image ori = ReadPng(folder + "/Ori.png");
  ASSERT_EQ(ori.channels, 3);
  EXPECT_EQ(ReadPng(folder + "/Conf.png").channels, 1);
  EXPECT_EQ(ReadPng(folder + "/Depth.png").channels, 1);
  for (size_t i = 0; i < 64 * 64; ++i) EXPECT_EQ(ori.pixels[i * 3 + 2], 0.0f);

  const Maps back = ReadLabMaps(folder);
  ASSERT_EQ(back.channels, 4);
  ASSERT_EQ(back.width, 64);
  const size_t n = 64 * 64;
  double worst_angle = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool hair = maps.data[i] > 0 || maps.data[n + i] > 0;
    EXPECT_EQ(back.data[i] > 0 || back.data[n + i] > 0, hair) << i;
    // Conf and depth: 8-bit quantisation only.
    EXPECT_NEAR(back.data[2 * n + i], maps.data[2 * n + i], 0.5 / 255 + 1e-6);
    EXPECT_NEAR(back.data[3 * n + i], maps.data[3 * n + i], 0.5 / 255 + 1e-6);
    if (!hair) continue;
    const double a = std::atan2(2 * maps.data[n + i] - 1, 2 * maps.data[i] - 1);
    const double b = std::atan2(2 * back.data[n + i] - 1, 2 * back.data[i] - 1);
    worst_angle = std::max(worst_angle, std::fabs(std::remainder(a - b, 2 * kPi)));
  }
  EXPECT_LT(worst_angle, 1.0 * kPi / 180);  // 8-bit direction: well under a degree
  std::filesystem::remove_all(folder);
}

TEST(LabMaps, KnownDirectionsGiveKnownColours) {
  // Right → R = 255, G = 128; up → R = 128, G = 255; down → G = 0 (y up in Ori.png).
  Maps maps(4, 1, 3);
  const float r[3] = {1.0f, 0.5f, 0.5f}, g[3] = {0.5f, 1.0f, 0.0f};
  for (int u = 0; u < 3; ++u) {
    maps.at(0, 0, u) = r[u];
    maps.at(1, 0, u) = g[u];
    maps.at(2, 0, u) = 1.0f;
  }
  const std::string folder = TempFolder("hairgan_lab_colours");
  WriteLabMaps(folder, maps);
  const Image ori = ReadPng(folder + "/Ori.png");
  EXPECT_EQ(std::lround(ori.at(0, 0, 0) * 255), 255);
  EXPECT_EQ(std::lround(ori.at(0, 0, 1) * 255), 128);
  EXPECT_EQ(std::lround(ori.at(1, 0, 1) * 255), 255);
  EXPECT_EQ(std::lround(ori.at(2, 0, 1) * 255), 0);
  std::filesystem::remove_all(folder);
}

TEST(LabMaps, AreaResizeKeepsDirectionAndRenormalises) {
  Rng rng(2);
  const double angle = 2.0;  // rad
  const Maps maps = RandomMaps(64, rng, angle);
  const std::string folder = TempFolder("hairgan_lab_resize");
  WriteLabMaps(folder, maps);
  const Maps small = ReadLabMaps(folder, 16);
  ASSERT_EQ(small.width, 16);
  ASSERT_EQ(small.height, 16);
  const size_t n = 16 * 16;
  int hair = 0;
  for (size_t i = 0; i < n; ++i) {
    const int u = static_cast<int>(i % 16), v = static_cast<int>(i / 16);
    // Depth ramp v/64 averaged over 4 rows: (4v + 1.5)/64.
    EXPECT_NEAR(small.data[3 * n + i], (4 * v + 1.5) / 64.0, 1.0 / 255);
    if (small.data[i] <= 0 && small.data[n + i] <= 0) continue;
    ++hair;
    const double x = 2 * small.data[i] - 1, y = 2 * small.data[n + i] - 1;
    EXPECT_NEAR(std::hypot(x, y), 1.0, 1e-5);
    EXPECT_NEAR(std::atan2(y, x), angle, 1.0 * kPi / 180) << u << "," << v;
    EXPECT_NEAR(small.data[2 * n + i], 0.6, 1.0 / 255);
  }
  // Disk of radius 64/3 px → about π(16/3)² ≈ 89 pixels at 16².
  EXPECT_GT(hair, 70);
  EXPECT_LT(hair, 110);
  std::filesystem::remove_all(folder);
}

TEST(LabMaps, MissingOrMismatchedFilesAreNamed) {
  const std::string folder = TempFolder("hairgan_lab_missing");
  try {
    ReadLabMaps(folder);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("Ori.png"), std::string::npos);
  }
  Rng rng(3);
  WriteLabMaps(folder, RandomMaps(16, rng));
  WritePng(folder + "/Depth.png", Image(8, 8, 1));
  try {
    ReadLabMaps(folder);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("Depth.png"), std::string::npos);
  }
  EXPECT_THROW(WriteLabMaps(folder, Maps(2, 4, 4)), InvalidArgument);
  std::filesystem::remove_all(folder);
}

// The three places X is read from: an x.npy, a folder with x.npy, a lab folder (resized).
TEST(LabMaps, NetworkInputFromFileFolderOrLabFolder) {
  const std::string folder = TempFolder("hairgan_network_input");
  std::filesystem::create_directories(folder);
  Rng rng(4);
  const Maps x = RandomMaps(16, rng);
  WriteMapsNpy(folder + "/x.npy", x);
  const Maps from_file = ReadNetworkInput(folder + "/x.npy", 16);
  const Maps from_folder = ReadNetworkInput(folder, 16);
  ASSERT_EQ(from_file.data.size(), x.data.size());
  EXPECT_EQ(from_folder.data, from_file.data);
  double worst = 0;
  for (size_t i = 0; i < x.data.size(); ++i)
    worst = std::max(worst, std::abs(double(from_file.data[i]) - x.data[i]));
  EXPECT_LE(worst, 0.5 / 255 + 1e-6);  // uint8 on disk
  try {
    ReadNetworkInput(folder, 32);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("the model expects 32"), std::string::npos) << e.what();
  }
  // A lab folder wins over x.npy and is resized to the asked size.
  WriteLabMaps(folder, RandomMaps(32, rng));
  const Maps lab = ReadNetworkInput(folder, 16);
  EXPECT_EQ(lab.channels, 4);
  EXPECT_EQ(lab.width, 16);
  EXPECT_NE(lab.data, from_folder.data);
  // A folder with neither.
  const std::string empty = TempFolder("hairgan_network_input_empty");
  std::filesystem::create_directories(empty);
  EXPECT_THROW(ReadNetworkInput(empty, 16), InvalidArgument);
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(empty);
}

}  // namespace
}  // namespace hairgan
