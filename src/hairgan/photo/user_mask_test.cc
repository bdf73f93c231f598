#include "hairgan/photo/user_mask.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/io/png.h"

namespace hairgan {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hairgan_user_mask";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A w × h grey mask whose left `hair_columns` columns are white.
std::string WriteMask(const std::string& name, int w, int h, int hair_columns,
                      const PngText& text = {}) {
  Image image(w, h, 1, 0.0f);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < hair_columns; ++u) image.at(u, v) = 1.0f;
  const std::string path = TempPath(name);
  WritePng(path, image, text);
  return path;
}

std::string ErrorMessage(const std::string& path, MaskSpace space, int s, int w, int h) {
  try {
    ReadUserMask(path, space, s, w, h);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UserMask, PhotoSizedMaskOfAnSBySPhotoIsInPhotoSpace) {
  // The photo is 64 × 64 and so is S: an unmarked mask is the photo's (it was painted on it).
  const std::string path = WriteMask("square.png", 64, 64, 10);
  const UserMask mask = ReadUserMask(path, MaskSpace::kAuto, 64, 64, 64);
  EXPECT_EQ(mask.space, MaskSpace::kPhoto);
  EXPECT_EQ(ReadUserMask(path, MaskSpace::kAligned, 64, 64, 64).space, MaskSpace::kAligned);
  size_t hair = 0;
  for (uint8_t m : mask.pixels) hair += m;
  EXPECT_EQ(hair, 10u * 64);
  EXPECT_EQ(mask.pixels[9], 1);
  EXPECT_EQ(mask.pixels[10], 0);
}

TEST(UserMask, MaskPngThatHairganWroteIsAligned) {
  std::vector<uint8_t> bytes(32 * 32, 0);
  for (int i = 0; i < 100; ++i) bytes[i] = 1;
  const std::string path = TempPath("written.png");
  WriteAlignedMaskPng(path, bytes, 32);
  EXPECT_EQ(ReadPngText(path).at(kMaskSpaceKey), "aligned");
  // Marked aligned: taken as aligned even where the photo has the same size.
  const UserMask mask = ReadUserMask(path, MaskSpace::kAuto, 32, 32, 32);
  EXPECT_EQ(mask.space, MaskSpace::kAligned);
  EXPECT_EQ(mask.pixels, bytes);
  // The mark does not override a size that does not fit S (another preset): the photo's size.
  EXPECT_EQ(ReadUserMask(path, MaskSpace::kAuto, 64, 32, 32).space, MaskSpace::kPhoto);
}

TEST(UserMask, SizeDecidesAnUnmarkedMask) {
  const std::string aligned = WriteMask("s.png", 64, 64, 3);
  EXPECT_EQ(ReadUserMask(aligned, MaskSpace::kAuto, 64, 300, 200).space, MaskSpace::kAligned);
  const std::string photo = WriteMask("photo.png", 300, 200, 3);
  const UserMask mask = ReadUserMask(photo, MaskSpace::kAuto, 64, 300, 200);
  EXPECT_EQ(mask.space, MaskSpace::kPhoto);
  EXPECT_EQ(mask.width, 300);
  EXPECT_EQ(mask.height, 200);
}

TEST(UserMask, WrongSizesAreNamed) {
  const std::string path = WriteMask("odd.png", 100, 50, 3);
  std::string m = ErrorMessage(path, MaskSpace::kAuto, 64, 300, 200);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("100x50"), std::string::npos) << m;
  EXPECT_NE(m.find("64x64"), std::string::npos) << m;
  EXPECT_NE(m.find("300x200"), std::string::npos) << m;
  m = ErrorMessage(path, MaskSpace::kAligned, 100, 100, 50);
  EXPECT_NE(m.find("aligned"), std::string::npos) << m;
  EXPECT_NE(m.find("100x100"), std::string::npos) << m;
  m = ErrorMessage(path, MaskSpace::kPhoto, 100, 100, 100);
  EXPECT_NE(m.find("photo (100x100)"), std::string::npos) << m;
}

TEST(UserMask, SpaceNames) {
  for (MaskSpace s : {MaskSpace::kAuto, MaskSpace::kPhoto, MaskSpace::kAligned})
    EXPECT_EQ(ParseMaskSpace(MaskSpaceName(s)), s);
  EXPECT_THROW(ParseMaskSpace("model"), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
