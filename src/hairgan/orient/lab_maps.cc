#include "hairgan/orient/lab_maps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"

namespace hairgan {
namespace {

std::string Join(const std::string& folder, const char* name) {
  return (std::filesystem::path(folder) / name).string();
}

// Reads a PNG and checks it is square and, when `size` > 0, of that size.
Image ReadSquare(const std::string& path, int expected) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such file (lab maps)");
  Image image = ReadPng(path);
  if (image.width != image.height) {
    throw FormatError(path, -1,
                      "lab maps must be square, got " + std::to_string(image.width) + "x" +
                          std::to_string(image.height));
  }
  if (expected > 0 && image.width != expected) {
    throw FormatError(path, -1,
                      "size " + std::to_string(image.width) + " differs from Ori.png's " +
                          std::to_string(expected));
  }
  return image;
}

float Grey(const Image& image, size_t i) {
  const float* p = &image.pixels[i * image.channels];
  return image.channels >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
}

cv::Mat AreaResize(const std::vector<float>& plane, int from, int to) {
  cv::Mat src(from, from, CV_32F, const_cast<float*>(plane.data()));
  cv::Mat dst;
  cv::resize(src, dst, cv::Size(to, to), 0, 0, cv::INTER_AREA);
  return dst;
}

}  // namespace

Maps ReadLabMaps(const std::string& folder, int size) {
  const Image ori = ReadSquare(Join(folder, "Ori.png"), 0);
  const int s = ori.width;
  if (ori.channels < 3) throw FormatError(Join(folder, "Ori.png"), -1, "must be an RGB image");
  const Image conf = ReadSquare(Join(folder, "Conf.png"), s);
  const Image depth = ReadSquare(Join(folder, "Depth.png"), s);
  const size_t n = static_cast<size_t>(s) * s;
  // Planes at the file's size: coverage, coverage-weighted vector, confidence, depth.
  std::vector<float> cover(n, 0.0f), vx(n, 0.0f), vy(n, 0.0f), c(n, 0.0f), d(n);
  for (size_t i = 0; i < n; ++i) {
    const float r = ori.pixels[i * ori.channels], g = ori.pixels[i * ori.channels + 1];
    d[i] = Grey(depth, i);
    if (r <= 0 && g <= 0) continue;
    const float x = 2 * r - 1, y = 2 * g - 1, length = std::hypot(x, y);
    cover[i] = 1.0f;
    if (length > 1e-6f) {
      vx[i] = x / length;
      vy[i] = y / length;
    }
    c[i] = Grey(conf, i);
  }
  const int out = size > 0 ? size : s;
  Maps maps(4, out, out);
  const size_t m = static_cast<size_t>(out) * out;
  if (out == s) {
    for (size_t i = 0; i < n; ++i) {
      if (cover[i] > 0) {
        maps.data[i] = (vx[i] + 1) * 0.5f;
        maps.data[m + i] = (vy[i] + 1) * 0.5f;
        maps.data[2 * m + i] = c[i];
      }
      maps.data[3 * m + i] = d[i];
    }
    return maps;
  }
  const cv::Mat cover_r = AreaResize(cover, s, out), vx_r = AreaResize(vx, s, out),
                vy_r = AreaResize(vy, s, out), c_r = AreaResize(c, s, out),
                d_r = AreaResize(d, s, out);
  for (int v = 0; v < out; ++v) {
    for (int u = 0; u < out; ++u) {
      const size_t i = static_cast<size_t>(v) * out + u;
      maps.data[3 * m + i] = d_r.at<float>(v, u);
      const float coverage = cover_r.at<float>(v, u);
      if (coverage < 0.5f) continue;
      const float x = vx_r.at<float>(v, u), y = vy_r.at<float>(v, u);
      const float length = std::hypot(x, y);
      const float ux = length > 1e-6f ? x / length : 0.0f, uy = length > 1e-6f ? y / length : 1.0f;
      maps.data[i] = (ux + 1) * 0.5f;
      maps.data[m + i] = (uy + 1) * 0.5f;
      maps.data[2 * m + i] = std::clamp(c_r.at<float>(v, u) / coverage, 0.0f, 1.0f);
    }
  }
  return maps;
}

Maps ReadNetworkInput(const std::string& input, int size) {
  namespace fs = std::filesystem;
  std::string npy = input;
  if (fs::is_directory(input)) {
    if (fs::exists(fs::path(input) / "Ori.png")) return ReadLabMaps(input, size);
    npy = (fs::path(input) / "x.npy").string();
    if (!fs::exists(npy)) {
      throw InvalidArgument(input +
                            ": no x.npy (a `hairgan orient` folder) and no Ori.png (a lab folder)");
    }
  }
  Maps x = ReadMapsNpy(npy);
  if (x.width != size) {
    throw InvalidArgument(npy + ": maps are " + std::to_string(x.width) + "², the model expects " +
                          std::to_string(size) + "² (recompute them at that size)");
  }
  return x;
}

void WriteLabMaps(const std::string& folder, const Maps& maps) {
  CheckArgument(maps.channels == 3 || maps.channels == 4,
                "WriteLabMaps: X must have 3 or 4 channels, got " + std::to_string(maps.channels));
  MakeDirectories(folder);
  const size_t n = static_cast<size_t>(maps.width) * maps.height;
  Image ori(maps.width, maps.height, 3), conf(maps.width, maps.height, 1);
  for (size_t i = 0; i < n; ++i) {
    ori.pixels[i * 3] = maps.data[i];
    ori.pixels[i * 3 + 1] = maps.data[n + i];
    conf.pixels[i] = maps.data[2 * n + i];
  }
  WritePng(Join(folder, "Ori.png"), ori);
  WritePng(Join(folder, "Conf.png"), conf);
  if (maps.channels == 4) {
    Image depth(maps.width, maps.height, 1);
    for (size_t i = 0; i < n; ++i) depth.pixels[i] = maps.data[3 * n + i];
    WritePng(Join(folder, "Depth.png"), depth);
  }
}

}  // namespace hairgan
