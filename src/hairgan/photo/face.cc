#include "hairgan/photo/face.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "hairgan/orient/orientation.h"

namespace hairgan {
namespace {

// The smallest face (box width, pixels) that dlib's detector finds without up-sampling, and the
// face width the landmarks are fitted at (at least).
constexpr double kDetectorFaceSide = 80;
constexpr double kLandmarkFaceSide = 80;
// A detection counts as a face when its score is at least this fraction of the best one's.
constexpr double kSureScore = 0.5;

struct DlibModels {
  std::mutex mutex;
  std::unique_ptr<dlib::frontal_face_detector> detector;
  std::map<std::string, std::shared_ptr<const dlib::shape_predictor>> predictors;
};

DlibModels& Models() {
  static DlibModels models;
  return models;
}

std::shared_ptr<const dlib::shape_predictor> LoadPredictor(const std::string& path) {
  DlibModels& m = Models();
  std::lock_guard<std::mutex> lock(m.mutex);
  auto it = m.predictors.find(path);
  if (it != m.predictors.end()) return it->second;
  if (!std::filesystem::is_regular_file(path))
    throw IoError(path +
                  ": no such file (dlib 68-landmark shape predictor; Debian package "
                  "libdlib-data)");
  auto predictor = std::make_shared<dlib::shape_predictor>();
  try {
    dlib::deserialize(path) >> *predictor;
  } catch (const std::exception& e) {
    throw FormatError(path, -1, std::string("not a dlib shape predictor: ") + e.what());
  }
  if (predictor->num_parts() != 68)
    throw FormatError(path, -1,
                      "shape predictor has " + std::to_string(predictor->num_parts()) +
                          " landmarks, 68 expected");
  m.predictors[path] = predictor;
  return predictor;
}

// Faces found by dlib's detector with their scores (the SVM's margin: > 0 = a face, larger =
// surer), boxes in `grey`'s pixels.
struct ScoredFace {
  double score = 0;
  dlib::rectangle box;
};

std::vector<ScoredFace> Detect(const dlib::array2d<unsigned char>& grey, int upsample) {
  DlibModels& m = Models();
  std::lock_guard<std::mutex> lock(m.mutex);
  if (!m.detector)
    m.detector = std::make_unique<dlib::frontal_face_detector>(dlib::get_frontal_face_detector());
  std::vector<std::pair<double, dlib::rectangle>> found;
  if (upsample == 0) {
    (*m.detector)(grey, found);
  } else {
    dlib::array2d<unsigned char> up;
    dlib::assign_image(up, grey);
    for (int i = 0; i < upsample; ++i) dlib::pyramid_up(up);
    (*m.detector)(up, found);
  }
  const double f = std::pow(2.0, -upsample);
  std::vector<ScoredFace> faces;
  for (const auto& [score, r] : found)
    faces.push_back(
        {score, dlib::rectangle(std::lround(r.left() * f), std::lround(r.top() * f),
                                std::lround(r.right() * f), std::lround(r.bottom() * f))});
  return faces;
}

// 8-bit luminance of an Image scaled by `scale` (area average when shrinking).
dlib::array2d<unsigned char> GreyImage(const Image& photo, double scale) {
  const std::vector<float> lum = Luminance(photo);
  const int w = std::max(1, static_cast<int>(std::lround(photo.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(photo.height * scale)));
  dlib::array2d<unsigned char> out(h, w);
  const double sx = static_cast<double>(photo.width) / w,
               sy = static_cast<double>(photo.height) / h;
  for (int y = 0; y < h; ++y) {
    const int y0 = static_cast<int>(y * sy), y1 = std::max(y0 + 1, static_cast<int>((y + 1) * sy));
    for (int x = 0; x < w; ++x) {
      const int x0 = static_cast<int>(x * sx),
                x1 = std::max(x0 + 1, static_cast<int>((x + 1) * sx));
      double sum = 0;
      for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx) sum += lum[static_cast<size_t>(yy) * photo.width + xx];
      out[y][x] = static_cast<unsigned char>(
          std::clamp(std::lround(255.0 * sum / ((x1 - x0) * (y1 - y0))), 0L, 255L));
    }
  }
  return out;
}

}  // namespace

void LoadFaceModels(const FaceOptions& options) {
  LoadPredictor(options.predictor_path);
  DlibModels& m = Models();
  std::lock_guard<std::mutex> lock(m.mutex);
  if (!m.detector)
    m.detector = std::make_unique<dlib::frontal_face_detector>(dlib::get_frontal_face_detector());
}

void FaceOptions::Check() const {
  CheckArgument(!predictor_path.empty(), "face predictor_path must not be empty");
  CheckArgument(detection_max_side >= 128,
                "face detection_max_side must be ≥ 128, got " + std::to_string(detection_max_side));
  CheckArgument(upsample >= 0 && upsample <= 2,
                "face upsample must be in [0, 2], got " + std::to_string(upsample));
  CheckArgument(min_image_side >= 32,
                "face min_image_side must be ≥ 32, got " + std::to_string(min_image_side));
  CheckArgument(min_face_side >= 16,
                "face min_face_side must be ≥ 16, got " + std::to_string(min_face_side));
}

std::vector<uint8_t> NearestFaceRegion(const FaceDetection& detection, int width, int height) {
  CheckArgument(width >= 1 && height >= 1, "NearestFaceRegion: the photo size must be ≥ 1 × 1");
  std::vector<FaceBox> boxes{detection.box};
  boxes.insert(boxes.end(), detection.other_boxes.begin(), detection.other_boxes.end());
  for (const FaceBox& b : boxes)
    CheckArgument(b.Width() > 0 && b.Height() > 0, "NearestFaceRegion: empty face box");
  std::vector<uint8_t> region(static_cast<size_t>(width) * height, 1);
  if (boxes.size() == 1) return region;
  auto distance2 = [](const FaceBox& b, double x, double y) {
    const double dx = x - 0.5 * (b.left + b.right), dy = y - 0.5 * (b.top + b.bottom);
    return (dx * dx + dy * dy) / (b.Width() * b.Width());
  };
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double x = u + 0.5, y = v + 0.5, own = distance2(boxes[0], x, y);
      for (size_t i = 1; i < boxes.size(); ++i)
        if (distance2(boxes[i], x, y) < own) {
          region[static_cast<size_t>(v) * width + u] = 0;
          break;
        }
    }
  return region;
}

FaceDetection DetectFace(const FaceOptions& options, const Image& photo,
                         const std::string& photo_name_for_errors) {
  options.Check();
  const std::string& name = photo_name_for_errors;
  if (photo.width < options.min_image_side || photo.height < options.min_image_side)
    throw InvalidArgument(name + ": photo of " + std::to_string(photo.width) + "x" +
                          std::to_string(photo.height) + " pixels is too small (at least " +
                          std::to_string(options.min_image_side) + "x" +
                          std::to_string(options.min_image_side) + " needed)");
  const auto predictor = LoadPredictor(options.predictor_path);

  const int longer = std::max(photo.width, photo.height);
  const double scale = std::min(1.0, static_cast<double>(options.detection_max_side) / longer);
  const dlib::array2d<unsigned char> small = GreyImage(photo, scale);
  std::vector<ScoredFace> faces = Detect(small, options.upsample);
  // Small faces: while none is found or the largest is under the size the detector finds
  // without up-sampling, detect again on the photo doubled (up to 2 steps in all), as long as a
  // doubling still reaches faces that min_face_side accepts.
  auto largest_width = [&](const std::vector<ScoredFace>& found) {
    double widest = 0;
    for (const ScoredFace& f : found) widest = std::max(widest, (f.box.width() + 1.0) / scale);
    return widest;
  };
  for (int up = options.upsample;
       up < 2 && kDetectorFaceSide / std::pow(2.0, up) / scale > options.min_face_side &&
       largest_width(faces) < kDetectorFaceSide / scale;) {
    std::vector<ScoredFace> more = Detect(small, ++up);
    if (!more.empty()) faces = std::move(more);
  }
  if (faces.empty()) throw FaceNotFound("no face found in " + name);
  // The faces the detector is sure of: a score of at least kSureScore of the best one's (a
  // false detection on a pattern scores near the threshold 0: 0.06 on the example photo's suit,
  // where her face scores 1.5). The largest of them is the person's.
  double best = faces[0].score;
  for (const ScoredFace& f : faces) best = std::max(best, f.score);
  std::vector<const ScoredFace*> sure;
  for (const ScoredFace& f : faces)
    if (f.score >= kSureScore * best) sure.push_back(&f);
  const dlib::rectangle* largest = &sure[0]->box;
  for (const ScoredFace* f : sure)
    if (f->box.area() > largest->area()) largest = &f->box;

  FaceDetection out;
  out.face_count = static_cast<int>(faces.size());
  const double inv = 1.0 / scale;
  auto box_of = [&](const dlib::rectangle& r) {
    return FaceBox{r.left() * inv, r.top() * inv, (r.right() + 1) * inv, (r.bottom() + 1) * inv};
  };
  out.box = box_of(*largest);
  for (const ScoredFace* f : sure)
    if (&f->box != largest) out.other_boxes.push_back(box_of(f->box));
  if (out.box.Width() < options.min_face_side)
    throw InvalidArgument("no face found in " + name + " large enough: the largest face is " +
                          std::to_string(std::lround(out.box.Width())) + " pixels wide, at least " +
                          std::to_string(options.min_face_side) + " needed");
  // Landmarks on the full-resolution photo, up-sampled (bilinear) so that the face is at least
  // kLandmarkFaceSide pixels wide: the shape predictor's integer positions are too coarse on a
  // small face.
  const double zoom =
      std::max(1.0, std::pow(2.0, std::ceil(std::log2(kLandmarkFaceSide / out.box.Width()))));
  dlib::array2d<unsigned char> full_resolution;
  if (scale != 1.0 || zoom != 1.0) full_resolution = GreyImage(photo, 1.0);
  if (zoom != 1.0) {
    dlib::array2d<unsigned char> zoomed(std::lround(photo.height * zoom),
                                        std::lround(photo.width * zoom));
    dlib::resize_image(full_resolution, zoomed);  // bilinear
    dlib::swap(full_resolution, zoomed);
  }
  const dlib::array2d<unsigned char>& full =
      (scale == 1.0 && zoom == 1.0) ? small : full_resolution;
  const dlib::rectangle box(std::lround(out.box.left * zoom), std::lround(out.box.top * zoom),
                            std::lround(out.box.right * zoom) - 1,
                            std::lround(out.box.bottom * zoom) - 1);
  const dlib::full_object_detection shape = (*predictor)(full, box);
  out.landmarks.resize(landmarks68::kCount);
  for (int i = 0; i < landmarks68::kCount; ++i)
    out.landmarks[i] =
        Eigen::Vector2d((shape.part(i).x() + 0.5) / zoom, (shape.part(i).y() + 0.5) / zoom);
  return out;
}

}  // namespace hairgan
