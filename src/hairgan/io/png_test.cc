#include "hairgan/io/png.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/picture_size.h"

namespace hairgan {
namespace {

TEST(Png, RoundTripEveryChannelCount) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_test.png").string();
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

TEST(Png, SamplesAreClampedAndRoundedHalfAwayFromZero) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_round.png").string();
  // Every byte value k, just below and at the half-way points (k + 0.5) / 255, and out-of-range
  // or non-finite samples.
  std::vector<float> samples;
  for (int k = 0; k < 256; ++k) {
    const float half = (k + 0.5f) / 255.0f;
    samples.insert(samples.end(),
                   {k / 255.0f, std::nextafter(half, 0.0f), half, std::nextafter(half, 1.0f)});
  }
  samples.insert(samples.end(), {-0.25f, 1.5f, std::nanf(""), INFINITY, -INFINITY, 0.0f});
  Image image(static_cast<int>(samples.size()), 1, 1);
  image.pixels = samples;
  WritePng(path, image);
  const Image back = ReadPng(path);
  ASSERT_EQ(back.pixels.size(), samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const float v = std::isfinite(samples[i]) ? std::clamp(samples[i], 0.0f, 1.0f) : 0.0f;
    EXPECT_EQ(back.pixels[i] * 255.0f, static_cast<float>(std::lround(v * 255.0f)))
        << "sample " << i << " = " << samples[i];
  }
  std::remove(path.c_str());
}

TEST(Png, LargeNoisyPictureRoundTrips) {
  // Many deflate blocks and every filter input: a 700 x 300 RGB picture of noise and gradients.
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_large.png").string();
  Image image(700, 300, 3);
  uint32_t state = 12345;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    image.pixels[i] = (i % 3 == 0 ? (state >> 24) : (i / 3 % 700) * 255 / 699) / 255.0f;
  }
  WritePng(path, image);
  EXPECT_EQ(ReadPng(path).pixels, image.pixels);
  // The chunk after IHDR says the samples are sRGB (rendering intent 0, perceptual).
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  ASSERT_GT(bytes.size(), 46u);
  EXPECT_EQ(std::string(bytes.begin() + 37, bytes.begin() + 41), "sRGB");
  EXPECT_EQ(bytes[41], 0);
  std::remove(path.c_str());
}

TEST(Png, TextChunksRoundTripAndKeepThePixels) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_text.png").string();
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

// CRC-32 (PNG / zlib polynomial, reflected), to forge a header libpng accepts.
uint32_t Crc32(const uint8_t* data, size_t size) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

TEST(Png, OversizedHeaderIsRefusedBeforeDecoding) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_big.png").string();
  WritePng(path, Image(4, 3, 3, 0.5f));
  std::vector<uint8_t> bytes = ReadFileBytes(path);
  // IHDR: length at 8, type at 12, width and height at 16 and 20, CRC of type + data at 29.
  const uint8_t size[8] = {0, 1, 0x86, 0xA0, 0, 1, 0x86, 0xA0};  // 100000 x 100000
  std::copy(size, size + 8, bytes.begin() + 16);
  const uint32_t crc = Crc32(bytes.data() + 12, 17);
  for (int i = 0; i < 4; ++i) bytes[29 + i] = static_cast<uint8_t>(crc >> (24 - 8 * i));
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  try {
    ReadPng(path);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ": PNG picture of 100000 x 100000 pixels is larger than "
                                         "hairgan's limit of 100000000 pixels");
  }
  std::remove(path.c_str());
}

TEST(PictureSize, LimitAndJpegFrameHeader) {
  EXPECT_NO_THROW(CheckImageSize("a.png", "PNG", 10000, 10000));  // exactly 100 million
  EXPECT_THROW(CheckImageSize("a.png", "PNG", 10001, 10000), FormatError);
  EXPECT_THROW(CheckImageSize("a.png", "PNG", 0, 10), FormatError);
  // SOI, an APP0 segment of 16 bytes, a fill byte, SOF2 (progressive): length 17, precision 8,
  // height 0x3000 = 12288, width 0x2800 = 10240 (125.8 million pixels).
  std::vector<uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10};
  jpeg.resize(jpeg.size() + 14, 0);
  const std::vector<uint8_t> sof = {0xFF, 0xFF, 0xC2, 0x00, 0x11, 0x08, 0x30, 0x00, 0x28, 0x00};
  jpeg.insert(jpeg.end(), sof.begin(), sof.end());
  try {
    CheckPictureHeaderSize(jpeg, "b.jpg");
    ADD_FAILURE();
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()),
              "b.jpg: JPEG picture of 10240 x 12288 pixels is larger than hairgan's limit of "
              "100000000 pixels");
  }
  jpeg[jpeg.size() - 4] = 0x10;  // height 4096: 41.9 million pixels pass
  EXPECT_NO_THROW(CheckPictureHeaderSize(jpeg, "b.jpg"));
  const std::vector<uint8_t> text = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'i', 'c'};
  EXPECT_NO_THROW(CheckPictureHeaderSize(text, "c.txt"));  // left to the decoder
}

TEST(Png, GarbageIsAFormatErrorNamingTheFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hairgan_png_bad.png").string();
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
