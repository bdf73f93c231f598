#include "hairgan/io/png.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/picture_size.h"

namespace hairgan {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

uint32_t ReadBigEndian(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

void AppendBigEndian(uint32_t value, std::vector<uint8_t>* out) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<uint8_t>(value >> shift));
}

// One tEXt chunk: length, type, keyword NUL text, CRC-32 of type and data.
std::vector<uint8_t> TextChunk(const std::string& path, const std::string& keyword,
                               const std::string& text) {
  const bool keyword_ok = !keyword.empty() && keyword.size() <= 79 && keyword.front() != ' ' &&
                          keyword.back() != ' ' &&
                          std::all_of(keyword.begin(), keyword.end(), [](char c) {
                            const auto u = static_cast<unsigned char>(c);
                            return (u >= 32 && u <= 126) || u >= 161;
                          });
  CheckArgument(keyword_ok,
                path + ": PNG text keyword '" + keyword + "' is not 1-79 printable characters");
  CheckArgument(text.find('\0') == std::string::npos,
                path + ": PNG text of '" + keyword + "' holds a NUL");
  std::vector<uint8_t> data = {'t', 'E', 'X', 't'};
  data.insert(data.end(), keyword.begin(), keyword.end());
  data.push_back(0);
  data.insert(data.end(), text.begin(), text.end());
  std::vector<uint8_t> chunk;
  AppendBigEndian(static_cast<uint32_t>(data.size() - 4), &chunk);
  chunk.insert(chunk.end(), data.begin(), data.end());
  AppendBigEndian(static_cast<uint32_t>(crc32(0, data.data(), static_cast<uInt>(data.size()))),
                  &chunk);
  return chunk;
}

// A float sample as a byte: clamped to [0, 1] (NaN and ±Inf as 0), × 255, rounded half away from
// zero (as std::lround; x − ⌊x⌋ is exact for a float below 2^23).
uint8_t SampleByte(float v) {
  if (!std::isfinite(v)) return 0;
  const float x = std::clamp(v, 0.0f, 1.0f) * 255.0f;
  const int whole = static_cast<int>(x);
  return static_cast<uint8_t>(whole + (x - static_cast<float>(whole) >= 0.5f ? 1 : 0));
}

// What libpng reported when it gave up (plain characters: libpng unwinds with longjmp, which must
// not skip a C++ destructor).
struct PngFailure {
  char message[256] = "";
};

[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(failure->message, sizeof(failure->message), "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// Appends the encoder's output to the std::vector<uint8_t> behind the io pointer.
void AppendEncoded(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  try {
    out->insert(out->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");
  }
}

// Encodes 8-bit samples (rows top to bottom, channels interleaved) as one PNG file in memory,
// marked sRGB (an sRGB chunk after IHDR, as libpng's simplified writer did).
// Every row is Paeth-filtered and deflated with zlib's run-length strategy: on reconstruct's
// pictures that is 3 to 8 times faster than libpng's default (adaptive filters, zlib level 6),
// and the files differ from its size by -1 % (photos) to +4 % (maps and renders). Returns false
// with `failure` filled when libpng fails.
bool EncodePng(const uint8_t* samples, int width, int height, int channels,
               std::vector<uint8_t>* out, PngFailure* failure) {
  static const int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                    PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGBA};
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(samples) + static_cast<size_t>(y) * width * channels;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, failure, OnPngError, OnPngWarning);
  if (png == nullptr) {
    std::snprintf(failure->message, sizeof(failure->message), "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    if (info == nullptr)
      std::snprintf(failure->message, sizeof(failure->message), "libpng could not start");
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, AppendEncoded, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               kColorTypes[channels - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);  // the samples are sRGB-encoded
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const Image& image, const PngText& text) {
  CheckArgument(image.channels >= 1 && image.channels <= 4,
                path + ": PNG needs 1 to 4 channels, got " + std::to_string(image.channels));
  CheckArgument(image.width > 0 && image.height > 0, path + ": empty image");
  std::vector<uint8_t> bytes(image.pixels.size());
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = SampleByte(image.pixels[i]);
  std::vector<uint8_t> encoded;
  encoded.reserve(bytes.size() / 2 + 1024);
  PngFailure failure;
  if (!EncodePng(bytes.data(), image.width, image.height, image.channels, &encoded, &failure))
    throw IoError(path + ": PNG encoding failed: " + failure.message);
  // The text goes right after IHDR (signature 8 bytes + IHDR chunk 25 bytes).
  constexpr size_t kAfterHeader = 8 + 25;
  for (const auto& [keyword, value] : text) {
    const std::vector<uint8_t> chunk = TextChunk(path, keyword, value);
    encoded.insert(encoded.begin() + kAfterHeader, chunk.begin(), chunk.end());
  }
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(encoded.data()),
              static_cast<std::streamsize>(encoded.size()));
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
  try {
    CheckImageSize(path, "PNG", png.width, png.height);  // before the pixel buffer is allocated
  } catch (...) {
    png_image_free(&png);
    throw;
  }
  int channels = PNG_IMAGE_SAMPLE_CHANNELS(png.format);
  static const png_uint_32 formats[] = {PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB,
                                        PNG_FORMAT_RGBA};
  if (png.format & PNG_FORMAT_FLAG_COLORMAP)
    channels = (png.format & PNG_FORMAT_FLAG_ALPHA) ? 4 : 3;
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

PngText ReadPngText(const std::string& path) {
  const std::vector<uint8_t> file = ReadFileBytes(path);
  if (file.size() < 8 || !std::equal(kSignature, kSignature + 8, file.begin()))
    throw FormatError(path, 0, "not a PNG file (no PNG signature)");
  PngText text;
  size_t at = 8;
  while (at + 12 <= file.size()) {
    const uint32_t length = ReadBigEndian(&file[at]);
    if (length > file.size() - at - 12)
      throw FormatError(path, static_cast<int64_t>(at), "PNG chunk runs past the end of the file");
    const std::string type(file.begin() + at + 4, file.begin() + at + 8);
    if (type == "IEND") break;
    if (type == "tEXt") {
      const auto begin = file.begin() + at + 8, end = begin + length;
      const auto nul = std::find(begin, end, uint8_t{0});
      if (nul != end) text[std::string(begin, nul)] = std::string(nul + 1, end);
    }
    at += 12 + length;
  }
  return text;
}

}  // namespace hairgan
