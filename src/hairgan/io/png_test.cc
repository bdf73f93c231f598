#include "hairgan/io/png.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

TEST(Png, RoundTripEveryChannelCount) {
  const std::string path = (std::filesystem::temp_directory_path() / "hairgan_png_test.png").string();
  for (int c = 1; c <= 4; ++c) {
    Image image(7, 5, c);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = (i * 37 % 256) / 255.0f;
    WritePng(path, image);
    const Image back = ReadPng(path);
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    ASSERT_EQ(back.channels, c);
    EXPECT_EQ(back.pixels, image.pixels) << c << " channels";
  }
  std::remove(path.c_str());
}

TEST(Png, TextChunksRoundTripAndKeepThePixels) {
  const std::string path = (std::filesystem::temp_directory_path() / "hairgan_png_text.png").string();
  Image image(9, 4, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = (i * 53 % 256) / 255.0f;
  WritePng(path, image, {{"hairgan:mask-space", "aligned"}, {"Comment", "two words"}});
  // libpng reads the file (the chunks' CRCs are right, or it would refuse them) ...
  EXPECT_EQ(ReadPng(path).pixels, image.pixels);
  // ... and both chunks come back.
  const PngText text = ReadPngText(path);
  ASSERT_EQ(text.size(), 2u);
  EXPECT_EQ(text.at("hairgan:mask-space"), "aligned");
  EXPECT_EQ(text.at("Comment"), "two words");
  WritePng(path, image);
  EXPECT_TRUE(ReadPngText(path).empty());
  EXPECT_THROW(WritePng(path, image, {{"", "x"}}), InvalidArgument);
  EXPECT_THROW(WritePng(path, image, {{" lead", "x"}}), InvalidArgument);
  EXPECT_THROW(WritePng(path, image, {{std::string(80, 'k'), "x"}}), InvalidArgument);
  std::remove(path.c_str());
}

TEST(Png, GarbageIsAFormatErrorNamingTheFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "hairgan_png_bad.png").string();
  std::ofstream(path, std::ios::binary) << "\x89PNG but not really";
  try {
    ReadPng(path);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hairgan
