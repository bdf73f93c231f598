#include "hairgan/orient/orient_picture.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/picture_size.h"
#include "hairgan/io/png.h"
#include "hairgan/orient/lab_maps.h"

namespace hairgan {

namespace {

// Reads a picture with OpenCV (any format it knows); `flags` as for cv::imread.
cv::Mat ReadPicture(const std::string& path, int flags, const char* what) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such file (" + what + ")");
  CheckPictureHeaderSize(ReadFileBytes(path), path);  // IoError for a folder
  cv::Mat picture;
  try {
    picture = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw FormatError(path, -1, std::string("cannot decode the ") + what + ": " + e.err);
  }
  if (picture.empty()) throw FormatError(path, -1, std::string("cannot decode the ") + what);
  return picture;
}

void CheckSize(const cv::Mat& picture, const cv::Mat& image, const std::string& path) {
  if (picture.cols != image.cols || picture.rows != image.rows) {
    throw InvalidArgument(path + ": size " + std::to_string(picture.cols) + "x" +
                          std::to_string(picture.rows) + " differs from the image's " +
                          std::to_string(image.cols) + "x" + std::to_string(image.rows));
  }
}

void Advance(Progress* progress) {
  if (progress) progress->Advance();
}

}  // namespace

void OrientPictureOptions::Check() const {
  orient.Check();
  diffuse.Check();
}

OrientedPicture OrientPicture(const OrientPictureOptions& options, const OrientPictureFiles& files,
                              Progress* progress) {
  options.Check();
  // The picture, BGR → RGB floats in [0, 1].
  const cv::Mat bgr = ReadPicture(files.image, cv::IMREAD_COLOR, "image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  const int w = rgb.cols, h = rgb.rows;
  const size_t n = static_cast<size_t>(w) * h;
  Image image(w, h, 3);
  for (int v = 0; v < h; ++v) {
    const uint8_t* row = rgb.ptr<uint8_t>(v);
    for (int i = 0; i < w * 3; ++i)
      image.pixels[static_cast<size_t>(v) * w * 3 + i] = row[i] / 255.0f;
  }
  OrientedPicture out;
  out.width = w;
  out.height = h;
  // The hair mask: grey > 127.
  const cv::Mat mask_picture = ReadPicture(files.mask, cv::IMREAD_GRAYSCALE, "mask");
  CheckSize(mask_picture, bgr, files.mask);
  out.mask.resize(n);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u)
      out.mask[static_cast<size_t>(v) * w + u] = mask_picture.at<uint8_t>(v, u) > 127;
  }
  // The reference growth direction, encoded like Ori.png; R = G = 0 means none there.
  DirectionField reference(w, h);
  if (!files.reference.empty()) {
    const cv::Mat ref = ReadPicture(files.reference, cv::IMREAD_COLOR, "reference");
    CheckSize(ref, bgr, files.reference);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const cv::Vec3b p = ref.at<cv::Vec3b>(v, u);  // B, G, R
        if (p[2] == 0 && p[1] == 0) continue;
        const size_t i = static_cast<size_t>(v) * w + u;
        reference.dx[i] = 2.0f * p[2] / 255.0f - 1.0f;
        reference.dy[i] = 2.0f * p[1] / 255.0f - 1.0f;
      }
    }
  }
  std::vector<float> depth;
  if (!files.depth.empty()) {
    const cv::Mat depth_picture = ReadPicture(files.depth, cv::IMREAD_GRAYSCALE, "depth");
    CheckSize(depth_picture, bgr, files.depth);
    depth.resize(n);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        depth[static_cast<size_t>(v) * w + u] = depth_picture.at<uint8_t>(v, u) / 255.0f;
      }
    }
  }
  out.has_depth = !depth.empty();

  out.field = EstimateOrientation(options.orient, image, out.mask);
  Advance(progress);
  const DirectionField directed = ResolveAmbiguity(out.field, reference, 0.0f, -1.0f);
  Advance(progress);
  out.directions = DiffuseDirections(options.diffuse, directed, out.mask);
  Advance(progress);
  out.x = EncodeMaps(out.directions, out.mask, depth);
  double confidence = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!out.mask[i]) continue;
    ++out.hair_pixels;
    confidence += out.field.confidence[i];
  }
  out.mean_confidence = out.hair_pixels ? confidence / out.hair_pixels : 0.0;
  return out;
}

std::vector<std::string> WriteOrientedPicture(const std::string& folder, const OrientedPicture& r) {
  MakeDirectories(folder);
  const std::filesystem::path out(folder);
  std::vector<std::string> names = {"Ori.png", "Conf.png"};
  Maps lab = r.x;
  if (!r.has_depth) {  // Ori.png and Conf.png only
    lab.channels = 3;
    lab.data.resize(3 * static_cast<size_t>(r.width) * r.height);
  } else {
    names.push_back("Depth.png");
  }
  WriteLabMaps(folder, lab);
  WritePng((out / "orientation_view.png").string(), DirectionColorView(r.directions, r.mask));
  WritePng((out / "orientation_raw_view.png").string(), OrientationColorView(r.field, r.mask));
  WriteMapsNpy((out / "x.npy").string(), r.x);
  for (const char* name : {"orientation_view.png", "orientation_raw_view.png", "x.npy"})
    names.push_back(name);
  return names;
}

}  // namespace hairgan
