#include "hairgan/photo/read_photo.h"

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/picture_size.h"

namespace hairgan {
namespace {

bool IsJpeg(const std::vector<uint8_t>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

// Entropy-coded data stuffs every FF byte as FF 00, so FF DA / FF D9 only occur as markers.
void CheckJpegComplete(const std::vector<uint8_t>& bytes, const std::string& path) {
  int64_t last_sos = -1;
  for (size_t i = 0; i + 1 < bytes.size(); ++i)
    if (bytes[i] == 0xFF && bytes[i + 1] == 0xDA) last_sos = static_cast<int64_t>(i);
  if (last_sos < 0)
    throw FormatError(path, -1, "JPEG without image data (no start-of-scan marker)");
  for (size_t i = last_sos; i + 1 < bytes.size(); ++i)
    if (bytes[i] == 0xFF && bytes[i + 1] == 0xD9) return;
  throw FormatError(path, static_cast<int64_t>(bytes.size()),
                    "truncated JPEG (no end-of-image marker after the image data)");
}

}  // namespace

Image ReadPhoto(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);  // IoError naming the path
  if (bytes.empty()) throw FormatError(path, 0, "empty file, not a picture");
  CheckPictureHeaderSize(bytes, path);
  if (IsJpeg(bytes)) CheckJpegComplete(bytes, path);
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw FormatError(path, -1, std::string("cannot decode the picture: ") + e.what());
  }
  if (bgr.empty())
    throw FormatError(path, -1, "cannot decode the picture (truncated or not an image)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image image(rgb.cols, rgb.rows, 3);
  for (int v = 0; v < rgb.rows; ++v) {
    const uint8_t* row = rgb.ptr<uint8_t>(v);
    float* out = &image.pixels[static_cast<size_t>(v) * rgb.cols * 3];
    for (int i = 0; i < rgb.cols * 3; ++i) out[i] = row[i] * (1.0f / 255.0f);
  }
  return image;
}

}  // namespace hairgan
