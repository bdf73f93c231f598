#include "hairgan/io/picture_size.h"

#include <algorithm>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

uint32_t BigEndian(const std::vector<uint8_t>& bytes, size_t at, int count) {
  uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[at + i];
  return value;
}

}  // namespace

void CheckImageSize(const std::string& path, const std::string& format, int64_t width,
                    int64_t height) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width <= 0 || height <= 0)
    throw FormatError(path, -1, format + " header gives an empty picture (" + size + " pixels)");
  if (width > kMaxImagePixels / height)
    throw FormatError(path, -1,
                      format + " picture of " + size +
                          " pixels is larger than hairgan's limit of " +
                          std::to_string(kMaxImagePixels) + " pixels");
}

// PNG: width and height are the first fields of the IHDR chunk at byte 16. JPEG: the segments
// before the first start-of-scan are walked to the start-of-frame marker (C0-CF except C4 DHT, C8
// JPG, CC DAC), whose height and width follow its length and precision.
void CheckPictureHeaderSize(const std::vector<uint8_t>& bytes, const std::string& path) {
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 24 && std::equal(kPng, kPng + 8, bytes.begin())) {
    CheckImageSize(path, "PNG", BigEndian(bytes, 16, 4), BigEndian(bytes, 20, 4));
    return;
  }
  if (bytes.size() < 3 || bytes[0] != 0xFF || bytes[1] != 0xD8 || bytes[2] != 0xFF) return;
  size_t at = 2;
  while (at + 9 <= bytes.size() && bytes[at] == 0xFF) {
    const uint8_t marker = bytes[at + 1];
    if (marker == 0xFF) {  // a fill byte before a marker
      ++at;
      continue;
    }
    if (marker == 0xDA) return;  // start of scan: no frame header before it
    const bool start_of_frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      CheckImageSize(path, "JPEG", BigEndian(bytes, at + 7, 2), BigEndian(bytes, at + 5, 2));
      return;
    }
    at += 2 + BigEndian(bytes, at + 2, 2);
  }
}

}  // namespace hairgan
