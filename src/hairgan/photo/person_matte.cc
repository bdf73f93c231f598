#include "hairgan/photo/person_matte.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/shipped_files.h"
#include "hairgan/net/tfjs_image_model.h"

namespace hairgan {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModelName = "selfie.json";
constexpr const char* kSetupHint = "install it with `bash scripts/setup.sh`";

struct LoadedMatteModel {
  net::TfjsImageModel model;
  int size = 0;  // S of the [1, S, S, 3] input
};

// Process-wide cache of loaded models, by path.
std::shared_ptr<const LoadedMatteModel> CachedModel(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const LoadedMatteModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(path); it != cache.end()) return it->second;
  if (!fs::is_regular_file(path))
    throw IoError("person matte model not found: " + path + " (" + kSetupHint +
                  ", or set HAIRGAN_PERSON_MATTE_MODEL to the path of selfie.json)");
  auto model = std::make_shared<LoadedMatteModel>();
  try {
    model->model = net::TfjsImageModel::Load(path);
  } catch (const FormatError& e) {
    // e.what() is "<json>: <problem>"; keep the file and add how to repair it.
    std::string problem = e.what();
    if (problem.rfind(e.path() + ": ", 0) == 0) problem = problem.substr(e.path().size() + 2);
    throw FormatError(e.path(), e.offset(),
                      problem + " (a damaged person matte model: reinstall it with `bash " +
                          "scripts/setup.sh`)");
  } catch (const IoError& e) {
    throw IoError(std::string(e.what()) + " (person matte model; " + kSetupHint + ")");
  }
  const net::TfjsImageModel& m = model->model;
  if (m.input_width() != m.input_height() || m.input_channels() != 3 || m.output_count() != 1)
    throw FormatError(path, -1,
                      "not a person matte model: needs one [1, S, S, 3] input and one output");
  model->size = m.input_width();
  cache.emplace(path, model);
  return model;
}

// Throws InvalidArgument, naming `caller`, unless `photo` is a non-empty RGB image.
void CheckRgbPhoto(const Image& photo, const char* caller) {
  CheckArgument(photo.width > 0 && photo.height > 0 && photo.channels == 3 &&
                    photo.pixels.size() == static_cast<size_t>(photo.width) * photo.height * 3,
                std::string(caller) + ": the photo must be a non-empty RGB image");
}

}  // namespace

void PersonMatteOptions::Check() const {
  CheckArgument(pad_value >= 0 && pad_value <= 1,
                "person matte pad_value must be in [0, 1], got " + std::to_string(pad_value));
  CheckArgument(threads >= 0,
                "person matte threads must be ≥ 0 (0 = all), got " + std::to_string(threads));
  CheckArgument(face_crop_widths >= 0 && face_crop_widths <= 20,
                "person matte face_crop_widths must be in [0, 20] (0 = the whole photo), got " +
                    std::to_string(face_crop_widths));
  CheckArgument(
      face_crop_above >= 0 && face_crop_above <= 1,
      "person matte face_crop_above must be in [0, 1], got " + std::to_string(face_crop_above));
}

std::vector<std::string> PersonMatteModelCandidates() {
  return ShippedFileCandidates(std::string("models/") + kModelName, "HAIRGAN_PERSON_MATTE_MODEL");
}

std::string PersonMatteModelPath(const PersonMatteOptions& options) {
  if (!options.model_path.empty()) return options.model_path;
  const std::vector<std::string> candidates = PersonMatteModelCandidates();
  for (const std::string& c : candidates)
    if (fs::is_regular_file(c)) return c;
  return candidates.empty() ? std::string("models/") + kModelName : candidates.front();
}

void LoadPersonMatteModel(const PersonMatteOptions& options) {
  options.Check();
  CachedModel(PersonMatteModelPath(options));
}

PersonMatte ComputePersonMatte(const PersonMatteOptions& options, const Image& rgb_photo) {
  options.Check();
  CheckRgbPhoto(rgb_photo, "ComputePersonMatte");
  PersonMatte out;
  out.model_path = PersonMatteModelPath(options);
  const std::shared_ptr<const LoadedMatteModel> model = CachedModel(out.model_path);
  const int s = model->size;
  const int w = rgb_photo.width, h = rgb_photo.height;

  // Letterbox into S × S.
  const double k = static_cast<double>(s) / std::max(w, h);
  const int fit_w = std::clamp(static_cast<int>(std::lround(k * w)), 1, s);
  const int fit_h = std::clamp(static_cast<int>(std::lround(k * h)), 1, s);
  const int off_x = (s - fit_w) / 2, off_y = (s - fit_h) / 2;
  const cv::Mat photo(h, w, CV_32FC3, const_cast<float*>(rgb_photo.pixels.data()));
  Image input(s, s, 3, static_cast<float>(options.pad_value));
  cv::Mat canvas(s, s, CV_32FC3, input.pixels.data());
  cv::Mat fitted = canvas(cv::Rect(off_x, off_y, fit_w, fit_h));
  cv::resize(photo, fitted, fitted.size(), 0, 0,
             fit_w < w || fit_h < h ? cv::INTER_AREA : cv::INTER_LINEAR);
  CheckArgument(fitted.data == canvas.data + (off_y * s + off_x) * 3 * sizeof(float),
                "ComputePersonMatte: resize did not write in place");

  const Image prob = model->model.Run(input, options.threads).at(0);
  if (prob.width != s || prob.height != s || prob.channels != 1)
    throw FormatError(out.model_path, -1,
                      "not a person matte model: its output is not [1, " + std::to_string(s) +
                          ", " + std::to_string(s) + ", 1]");

  // Back to the photo's pixel grid (OpenCV's integer-centred coordinates: src = M·dst), from the
  // fitted part of the output only (so the photo's edge pixels replicate the matte's edge instead
  // of blending in the letterbox border).
  out.input_size = s;
  out.scale_x = static_cast<double>(fit_w) / w;
  out.scale_y = static_cast<double>(fit_h) / h;
  out.offset_x = off_x;
  out.offset_y = off_y;
  const cv::Mat matte = cv::Mat(s, s, CV_32F, const_cast<float*>(prob.pixels.data()))(
                            cv::Rect(off_x, off_y, fit_w, fit_h))
                            .clone();
  const cv::Mat m = (cv::Mat_<double>(2, 3) << out.scale_x, 0, 0.5 * out.scale_x - 0.5, 0,
                     out.scale_y, 0.5 * out.scale_y - 0.5);
  out.probability = Image(w, h, 1);
  cv::Mat dst(h, w, CV_32F, out.probability.pixels.data());
  cv::warpAffine(matte, dst, m, dst.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  CheckArgument(dst.data == reinterpret_cast<uchar*>(out.probability.pixels.data()),
                "ComputePersonMatte: warp did not write in place");
  for (float& p : out.probability.pixels) p = std::clamp(p, 0.0f, 1.0f);
  return out;
}

MatteCrop FaceMatteCrop(const PersonMatteOptions& options, int photo_width, int photo_height,
                        const std::vector<Eigen::Vector2d>& landmarks) {
  options.Check();
  CheckArgument(landmarks.size() == 68, "FaceMatteCrop: need the 68 face landmarks");
  MatteCrop crop;
  if (options.face_crop_widths == 0) return crop;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : landmarks) centre += p;
  centre /= static_cast<double>(landmarks.size());
  const double face_width = (landmarks[16] - landmarks[0]).norm();
  const int size = static_cast<int>(std::ceil(options.face_crop_widths * face_width));
  if (size <= 0 || size >= std::max(photo_width, photo_height)) return crop;
  crop.size = size;
  crop.x = static_cast<int>(std::lround(centre.x() - 0.5 * size));
  crop.y = static_cast<int>(std::lround(centre.y() - options.face_crop_above * size));
  return crop;
}

PersonMatte ComputeFaceMatte(const PersonMatteOptions& options, const Image& rgb_photo,
                             const std::vector<Eigen::Vector2d>& landmarks) {
  const MatteCrop crop = FaceMatteCrop(options, rgb_photo.width, rgb_photo.height, landmarks);
  if (crop.size == 0) return ComputePersonMatte(options, rgb_photo);
  CheckRgbPhoto(rgb_photo, "ComputeFaceMatte");
  // The square and its part inside the photo, in photo pixels; square pixels = photo − corner.
  const cv::Rect square_rect(crop.x, crop.y, crop.size, crop.size);
  const cv::Rect inside = square_rect & cv::Rect(0, 0, rgb_photo.width, rgb_photo.height);
  const cv::Rect in_square = inside - square_rect.tl();
  Image square(crop.size, crop.size, 3, static_cast<float>(options.pad_value));
  cv::Mat(rgb_photo.height, rgb_photo.width, CV_32FC3,
          const_cast<float*>(rgb_photo.pixels.data()))(inside)
      .copyTo(cv::Mat(crop.size, crop.size, CV_32FC3, square.pixels.data())(in_square));
  const PersonMatte inner = ComputePersonMatte(options, square);
  PersonMatte out = inner;
  out.probability = Image(rgb_photo.width, rgb_photo.height, 1, 0.0f);
  cv::Mat(crop.size, crop.size, CV_32F,
          const_cast<float*>(inner.probability.pixels.data()))(in_square)
      .copyTo(cv::Mat(rgb_photo.height, rgb_photo.width, CV_32F,
                      out.probability.pixels.data())(inside));
  out.offset_x = inner.offset_x - inner.scale_x * crop.x;
  out.offset_y = inner.offset_y - inner.scale_y * crop.y;
  return out;
}

}  // namespace hairgan
