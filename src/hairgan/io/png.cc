#include "hairgan/io/png.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan {

void WritePng(const std::string& path, const Image& image) {
  CheckArgument(image.channels >= 1 && image.channels <= 4,
                path + ": PNG needs 1 to 4 channels, got " + std::to_string(image.channels));
  CheckArgument(image.width > 0 && image.height > 0, path + ": empty image");
  std::vector<uint8_t> bytes(image.pixels.size());
  for (size_t i = 0; i < bytes.size(); ++i) {
    const float v = std::isfinite(image.pixels[i]) ? image.pixels[i] : 0.0f;
    bytes[i] = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  static const png_uint_32 formats[] = {PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB,
                                        PNG_FORMAT_RGBA};
  png.format = formats[image.channels - 1];
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, bytes.data(), 0, nullptr)) {
    throw IoError(path + ": PNG encoding failed: " + png.message);
  }
  std::vector<uint8_t> encoded(size);
  if (!png_image_write_to_memory(&png, encoded.data(), &size, 0, bytes.data(), 0, nullptr)) {
    throw IoError(path + ": PNG encoding failed: " + png.message);
  }
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(encoded.data()), static_cast<std::streamsize>(size));
  });
}

Image ReadPng(const std::string& path) {
  const std::vector<uint8_t> file = ReadFileBytes(path);
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, file.data(), file.size())) {
    throw FormatError(path, 0, std::string("not a readable PNG: ") + png.message);
  }
  int channels = PNG_IMAGE_SAMPLE_CHANNELS(png.format);
  static const png_uint_32 formats[] = {PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB,
                                        PNG_FORMAT_RGBA};
  if (png.format & PNG_FORMAT_FLAG_COLORMAP) channels = (png.format & PNG_FORMAT_FLAG_ALPHA) ? 4 : 3;
  png.format = formats[channels - 1];
  std::vector<uint8_t> bytes(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, bytes.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw FormatError(path, -1, "PNG decoding failed: " + message);
  }
  Image image(static_cast<int>(png.width), static_cast<int>(png.height), channels);
  for (size_t i = 0; i < bytes.size(); ++i) image.pixels[i] = bytes[i] / 255.0f;
  return image;
}

}  // namespace hairgan
