#include "hairgan/photo/evaluate_masks.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <system_error>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/eval/reference_mask.h"
#include "hairgan/io/png.h"
#include "hairgan/photo/face.h"
#include "hairgan/photo/read_photo.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

constexpr int kEvaluationSeed = 0;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool IsPhotoFile(const fs::path& p) {
  static const char* kExtensions[] = {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp"};
  const std::string ext = Lower(p.extension().string());
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* e) { return ext == e; });
}

std::vector<fs::path> ListFiles(const std::string& dir) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw IoError("cannot list folder " + dir + ": " + ec.message());
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : it)
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string SizeText(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

}  // namespace

void EvaluateMasksOptions::Check() const {
  photo.Check();
  CheckArgument(photo.mask_path.empty(),
                "evaluate-masks: photo.mask_path must be empty (the automatic mask is measured)");
  CheckArgument(photo.landmarks.empty(),
                "evaluate-masks: photo.landmarks must be empty (faces are detected)");
}

std::vector<uint8_t> MaskToPhoto(const std::vector<uint8_t>& mask, int size,
                                 const Alignment& alignment, int width, int height) {
  CheckArgument(size > 0 && mask.size() == static_cast<size_t>(size) * size,
                "MaskToPhoto: mask of " + std::to_string(mask.size()) + " bytes is not " +
                    std::to_string(size) + "²");
  const Alignment a = alignment.Resized(size);
  auto at = [&](int u, int v) -> double {
    if (u < 0 || v < 0 || u >= size || v >= size) return 0.0;
    return mask[static_cast<size_t>(v) * size + u] != 0 ? 1.0 : 0.0;
  };
  std::vector<uint8_t> out(static_cast<size_t>(width) * height, 0);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      // Continuous model pixel → the grid of pixel centres (centre of (i, j) at (i + ½, j + ½)).
      const Eigen::Vector2d m = a.PhotoToModel({u + 0.5, v + 0.5}) - Eigen::Vector2d(0.5, 0.5);
      const int i = static_cast<int>(std::floor(m.x())), j = static_cast<int>(std::floor(m.y()));
      if (i < -1 || j < -1 || i >= size || j >= size) continue;
      const double fx = m.x() - i, fy = m.y() - j;
      const double value = (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
                           fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
      out[static_cast<size_t>(v) * width + u] = value >= 0.5 ? 1 : 0;
    }
  return out;
}

std::vector<uint8_t> ReadReferenceForPhoto(const std::string& reference_path, int width,
                                           int height) {
  if (Lower(fs::path(reference_path).extension().string()) == ".json") {
    const ReferenceMask r = ReadReferenceMask(reference_path);
    CheckArgument(r.width == width && r.height == height,
                  reference_path + ": reference of " + SizeText(r.width, r.height) +
                      " for a photo of " + SizeText(width, height));
    return RasterizeReferenceMask(r);
  }
  const Image png = ReadPng(reference_path);
  CheckArgument(png.width == width && png.height == height,
                reference_path + ": reference mask of " + SizeText(png.width, png.height) +
                    " for a photo of " + SizeText(width, height));
  std::vector<uint8_t> mask(static_cast<size_t>(width) * height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double luminance =
          png.channels >= 3
              ? 0.299 * png.at(u, v, 0) + 0.587 * png.at(u, v, 1) + 0.114 * png.at(u, v, 2)
              : png.at(u, v, 0);
      mask[static_cast<size_t>(v) * width + u] = std::lround(luminance * 255.0) > 127 ? 1 : 0;
    }
  return mask;
}

MaskEvaluation EvaluateMask(const EvaluateMasksOptions& options, const std::string& photo_path,
                            const std::string& reference_path, const Bust& bust) {
  options.Check();
  MaskEvaluation e;
  e.photo_path = photo_path;
  e.reference_path = reference_path;
  const Image photo = ReadPhoto(photo_path);
  e.width = photo.width;
  e.height = photo.height;
  const std::vector<uint8_t> reference = ReadReferenceForPhoto(reference_path, e.width, e.height);
  LoadFaceModels(options.photo.face);  // the one-off model load stays out of the timing
  // GrabCut (the automatic mask) initialises its colour models with k-means on OpenCV's global
  // random generator, so without a fixed state a photo's mask would depend on what ran before it.
  cv::setRNGSeed(kEvaluationSeed);
  PhotoOptions photo_options = options.photo;
  photo_options.cranium.enabled = false;  // the bust the hair grows on is not measured here
  const Stopwatch stopwatch;
  std::optional<PhotoResult> r;
  try {
    r.emplace(PhotoToMaps(photo_options, photo_path, bust));
  } catch (const FaceNotFound& error) {
    e.error = error.what();
    return e;
  } catch (const InvalidArgument& error) {
    // The options were checked above: this is the detector refusing a too small photo or face.
    e.error = error.what();
    return e;
  }
  e.seconds = stopwatch.Seconds();
  for (const auto& [stage, seconds] : r->timings)
    if (stage == "mask")
      e.mask_seconds = seconds;
    else if (stage == "matte")
      e.matte_seconds = seconds;
  e.face_count = r->face.face_count;
  const int s = r->aligned.width;
  const std::vector<uint8_t> predicted = MaskToPhoto(r->mask, s, r->alignment, e.width, e.height);
  e.metrics = CompareMasks(reference, predicted);
  e.warnings = r->warnings;
  if (!options.overlay_dir.empty()) {
    fs::create_directories(options.overlay_dir);
    Image out(e.width, e.height, 3);
    for (int v = 0; v < e.height; ++v)
      for (int u = 0; u < e.width; ++u) {
        const size_t i = static_cast<size_t>(v) * e.width + u;
        // Index (reference ? 1 : 0) + (predicted ? 2 : 0): none, missed, extra, agreed.
        const float tint[4][3] = {{0, 0, 0}, {0.1f, 0.2f, 1}, {1, 0.1f, 0.1f}, {0, 0.9f, 0}};
        const int code = (reference[i] ? 1 : 0) + (predicted[i] ? 2 : 0);
        for (int c = 0; c < 3; ++c) {
          const float p = photo.at(u, v, std::min(c, photo.channels - 1));
          out.at(u, v, c) = code == 0 ? 0.7f * p : 0.45f * p + 0.55f * tint[code][c];
        }
      }
    WritePng(
        (fs::path(options.overlay_dir) / (fs::path(photo_path).stem().string() + ".png")).string(),
        out);
  }
  e.evaluated = true;
  return e;
}

MaskEvaluationSummary SummarizeMaskEvaluations(std::vector<MaskEvaluation> photos) {
  MaskEvaluationSummary s;
  s.photos = std::move(photos);
  s.min_iou = 1.0;
  for (const MaskEvaluation& e : s.photos) {
    if (!e.evaluated) continue;
    ++s.evaluated;
    s.mean_iou += e.metrics.iou;
    s.mean_precision += e.metrics.precision;
    s.mean_recall += e.metrics.recall;
    s.min_iou = std::min(s.min_iou, e.metrics.iou);
    s.mean_seconds += e.seconds;
    s.mean_mask_seconds += e.mask_seconds;
  }
  if (s.evaluated == 0) {
    s.min_iou = 0;
    return s;
  }
  const double n = s.evaluated;
  s.mean_iou /= n;
  s.mean_precision /= n;
  s.mean_recall /= n;
  s.mean_seconds /= n;
  s.mean_mask_seconds /= n;
  return s;
}

MaskEvaluationSummary EvaluateMasks(const EvaluateMasksOptions& options,
                                    const std::string& photos_dir, const std::string& masks_dir) {
  options.Check();
  ListFiles(masks_dir);  // a missing masks folder is an IoError, not "no pair"
  std::vector<std::pair<fs::path, fs::path>> pairs;
  std::vector<std::string> without_reference;
  for (const fs::path& photo : ListFiles(photos_dir)) {
    if (!IsPhotoFile(photo)) continue;
    const fs::path json = fs::path(masks_dir) / (photo.stem().string() + ".json");
    const fs::path png = fs::path(masks_dir) / (photo.stem().string() + ".png");
    std::error_code ec;
    if (fs::is_regular_file(json, ec))
      pairs.emplace_back(photo, json);
    else if (fs::is_regular_file(png, ec) && !fs::equivalent(png, photo, ec))
      pairs.emplace_back(photo, png);
    else
      without_reference.push_back(photo.filename().string());
  }
  CheckArgument(!pairs.empty(), "evaluate-masks: no photo in " + photos_dir +
                                    " has a reference in " + masks_dir +
                                    " (NAME.json or NAME.png for photo NAME.jpg / NAME.png)");
  const Bust bust = Bust::Procedural();
  std::vector<MaskEvaluation> results;
  for (const auto& [photo, reference] : pairs)
    results.push_back(EvaluateMask(options, photo.string(), reference.string(), bust));
  MaskEvaluationSummary summary = SummarizeMaskEvaluations(std::move(results));
  summary.without_reference = std::move(without_reference);
  return summary;
}

}  // namespace hairgan
