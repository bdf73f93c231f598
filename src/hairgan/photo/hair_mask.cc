#include "hairgan/photo/hair_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/io/png.h"
#include "hairgan/orient/orientation.h"
#include "hairgan/photo/face.h"

namespace hairgan {
namespace {

using Eigen::Vector2d;

cv::Mat Disk(double radius_px) {
  const int r = std::max(0, static_cast<int>(std::lround(radius_px)));
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

// Bytes (non-zero = set) of an S × S plane shrunk to w × w: set where at least half is set.
cv::Mat ShrinkBinary(const std::vector<uint8_t>& bytes, int s, int w) {
  cv::Mat full(s, s, CV_8U);
  for (int i = 0; i < s * s; ++i) full.data[i] = bytes[i] ? 255 : 0;
  cv::Mat small;
  cv::resize(full, small, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  return small >= 128;
}

}  // namespace

void HairMaskOptions::Check() const {
  CheckArgument(work_size >= 64 && work_size <= 1024,
                "mask work_size must be in [64, 1024], got " + std::to_string(work_size));
  CheckArgument(grabcut_iterations >= 1 && grabcut_iterations <= 20,
                "mask grabcut_iterations must be in [1, 20]");
  CheckArgument(face_shrink >= 0 && face_shrink <= 0.5, "mask face_shrink must be in [0, 0.5]");
  CheckArgument(brow_drop >= 0 && brow_drop <= 1, "mask brow_drop must be in [0, 1]");
  CheckArgument(crown_fraction > 0 && crown_fraction < 1, "mask crown_fraction must be in (0, 1)");
  CheckArgument(crown_erode_m >= 0 && hair_band_m >= 0, "mask crown_erode_m, hair_band_m ≥ 0");
  CheckArgument(max_hair_reach_m > hair_band_m, "mask max_hair_reach_m must exceed hair_band_m");
  CheckArgument(texture_ratio >= 0 && texture_ratio < 1, "mask texture_ratio must be in [0, 1)");
  CheckArgument(texture_radius_m > 0 && face_margin_m >= 0,
                "mask texture_radius_m must be > 0 and face_margin_m ≥ 0");
  CheckArgument(max_hole_fraction >= 0 && max_hole_fraction <= 1,
                "mask max_hole_fraction must be in [0, 1]");
}

std::vector<uint8_t> EstimateHairMask(const HairMaskOptions& options, const Image& aligned,
                                      const std::vector<Vector2d>& aligned_landmarks,
                                      const std::vector<float>& bust_depth,
                                      const std::vector<uint8_t>& coverage, HairMaskSeeds* seeds) {
  options.Check();
  const int s = aligned.width;
  const size_t n = static_cast<size_t>(s) * s;
  CheckArgument(aligned.height == s && aligned.channels == 3,
                "EstimateHairMask: the aligned image must be S × S RGB");
  CheckArgument(aligned_landmarks.size() == landmarks68::kCount,
                "EstimateHairMask: 68 landmarks expected");
  CheckArgument(bust_depth.size() == n, "EstimateHairMask: bust depth map must be S × S");
  CheckArgument(coverage.empty() || coverage.size() == n,
                "EstimateHairMask: coverage must be empty or S × S");
  const int w = std::min(options.work_size, s);
  const double k = static_cast<double>(w) / s;  // full → work pixels
  const double mpp = ModelBox::Size().x() / w;  // metres per work pixel
  auto px = [&](double metres) { return metres / mpp; };

  // The image at work size, 8-bit BGR for GrabCut.
  cv::Mat rgb(s, s, CV_32FC3, const_cast<float*>(aligned.pixels.data()));
  cv::Mat small_rgb, bgr8;
  cv::resize(rgb, small_rgb, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  small_rgb.convertTo(bgr8, CV_8UC3, 255.0);
  cv::cvtColor(bgr8, bgr8, cv::COLOR_RGB2BGR);

  // Landmarks at work size, the eye line and "up".
  std::vector<Vector2d> l(aligned_landmarks.size());
  for (size_t i = 0; i < l.size(); ++i) l[i] = aligned_landmarks[i] * k;
  Vector2d eye_a = Vector2d::Zero(), eye_b = Vector2d::Zero();
  for (int i = 36; i < 42; ++i) eye_a += l[i] / 6.0;
  for (int i = 42; i < 48; ++i) eye_b += l[i] / 6.0;
  const Vector2d eye_mid = 0.5 * (eye_a + eye_b);
  const Vector2d across = (eye_b - eye_a).normalized();
  Vector2d up(across.y(), -across.x());
  if (up.y() > 0) up = -up;
  auto height_m = [&](const Vector2d& p) { return (p - eye_mid).dot(up) * mpp; };
  double h_brow = -1e9;
  for (int i = landmarks68::kBrowBegin; i < landmarks68::kBrowEnd; ++i)
    h_brow = std::max(h_brow, height_m(l[i]));
  const double h_chin = height_m(l[8]);

  // Head silhouette: the posed bust above the chin.
  std::vector<uint8_t> sil_full(n);
  for (size_t i = 0; i < n; ++i) sil_full[i] = bust_depth[i] > 0;
  const cv::Mat sil = ShrinkBinary(sil_full, s, w);
  cv::Mat height(w, w, CV_64F), head = cv::Mat::zeros(w, w, CV_8U);
  double h_top = h_brow;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const double h = height_m({u + 0.5, v + 0.5});
      height.at<double>(v, u) = h;
      if (sil.at<uint8_t>(v, u) && h > h_chin) {
        head.at<uint8_t>(v, u) = 255;
        h_top = std::max(h_top, h);
      }
    }
  cv::Mat distance;
  cv::distanceTransform(255 - head, distance, cv::DIST_L2, 5);

  // Face hull (brows lowered towards the eyes), shrunk.
  std::vector<cv::Point> face_points;
  for (int i = 0; i < 17; ++i)
    face_points.emplace_back(std::lround(l[i].x()), std::lround(l[i].y()));
  for (int i = landmarks68::kBrowBegin; i < landmarks68::kBrowEnd; ++i) {
    const Vector2d b = l[i] - options.brow_drop * (l[i] - eye_mid).dot(up) * up;
    face_points.emplace_back(std::lround(b.x()), std::lround(b.y()));
  }
  std::vector<cv::Point> hull;
  cv::convexHull(face_points, hull);
  cv::Mat face = cv::Mat::zeros(w, w, CV_8U);
  cv::fillConvexPoly(face, hull, cv::Scalar(255));
  const double face_width = (l[16] - l[0]).norm();
  cv::erode(face, face, Disk(options.face_shrink * face_width));

  // Seeds.
  cv::Mat labels(w, w, CV_8U, cv::Scalar(cv::GC_PR_BGD));
  cv::Mat band;
  cv::dilate(head, band, Disk(px(options.hair_band_m)));
  const double crown_h = h_brow + options.crown_fraction * (h_top - h_brow);
  cv::Mat crown = head.clone();
  crown.setTo(0, height <= crown_h);
  cv::erode(crown, crown, Disk(px(options.crown_erode_m)));
  const cv::Mat small_cover =
      coverage.empty() ? cv::Mat(w, w, CV_8U, cv::Scalar(255)) : ShrinkBinary(coverage, s, w);
  const Vector2d chin = l[8];
  const double jaw_half = 0.5 * face_width;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const double h = height.at<double>(v, u);
      uint8_t& label = labels.at<uint8_t>(v, u);
      if (band.at<uint8_t>(v, u) && h > h_chin) label = cv::GC_PR_FGD;
      if (h > h_chin && distance.at<float>(v, u) * mpp > options.max_hair_reach_m)
        label = cv::GC_BGD;
      if (crown.at<uint8_t>(v, u)) label = cv::GC_FGD;
      const Vector2d p(u + 0.5, v + 0.5);
      const bool neck =
          h < h_chin && h > h_chin - 0.12 && std::abs((p - chin).dot(across)) < 0.3 * jaw_half;
      if (face.at<uint8_t>(v, u) || neck || !small_cover.at<uint8_t>(v, u)) label = cv::GC_BGD;
    }
  const int fgd_count = cv::countNonZero(labels == cv::GC_FGD);
  if (fgd_count == 0)
    throw InvalidArgument(
        "EstimateHairMask: the head top lies outside the aligned image; "
        "give a hair mask instead");

  cv::Mat cut = labels.clone(), bgd_model, fgd_model;
  cv::grabCut(bgr8, cut, cv::Rect(), bgd_model, fgd_model, options.grabcut_iterations,
              cv::GC_INIT_WITH_MASK);
  cv::Mat hair = (cut == cv::GC_FGD) | (cut == cv::GC_PR_FGD);

  // Gabor cue: next to the face and above the eyes, drop "hair" that lacks the strand texture of
  // the crown (bare forehead and temples, whose colour is often close to blond or light brown
  // hair).
  if (options.texture_ratio > 0) {
    Image small_image(w, w, 3);
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w * 3; ++u)
        small_image.pixels[static_cast<size_t>(v) * w * 3 + u] = small_rgb.ptr<float>(v)[u];
    OrientOptions texture_options;
    texture_options.iterations = 1;
    const OrientationField field = EstimateOrientation(texture_options, small_image);
    cv::Mat texture(w, w, CV_32F, const_cast<float*>(field.confidence.data()));
    const int r = std::max(1, static_cast<int>(std::lround(px(options.texture_radius_m))));
    cv::Mat local;
    cv::blur(texture, local, cv::Size(2 * r + 1, 2 * r + 1));
    std::vector<float> crown_values;
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (labels.at<uint8_t>(v, u) == cv::GC_FGD) crown_values.push_back(local.at<float>(v, u));
    std::nth_element(crown_values.begin(), crown_values.begin() + crown_values.size() / 2,
                     crown_values.end());
    const float reference = crown_values[crown_values.size() / 2];
    cv::Mat near_face;
    cv::dilate(face, near_face, Disk(px(options.face_margin_m)));
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (near_face.at<uint8_t>(v, u) && hair.at<uint8_t>(v, u) && height.at<double>(v, u) > 0 &&
            height.at<double>(v, u) < crown_h &&
            local.at<float>(v, u) < options.texture_ratio * reference)
          hair.at<uint8_t>(v, u) = 0;
  }

  // Components touching the definite hair.
  cv::Mat components;
  const int count = cv::connectedComponents(hair, components, 8, CV_32S);
  std::vector<uint8_t> keep(count, 0);
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (labels.at<uint8_t>(v, u) == cv::GC_FGD) keep[components.at<int>(v, u)] = 1;
  keep[0] = 0;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const int c = components.at<int>(v, u);
      hair.at<uint8_t>(v, u) = (hair.at<uint8_t>(v, u) && keep[c]) ? 255 : 0;
    }
  // Small holes.
  const int area = cv::countNonZero(hair);
  cv::Mat holes, stats, centroids;
  const int hole_count = cv::connectedComponentsWithStats(255 - hair, holes, stats, centroids, 4);
  for (int c = 1; c < hole_count; ++c) {
    const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
    const int cw = stats.at<int>(c, cv::CC_STAT_WIDTH), ch = stats.at<int>(c, cv::CC_STAT_HEIGHT);
    const bool border = x == 0 || y == 0 || x + cw == w || y + ch == w;
    if (!border && stats.at<int>(c, cv::CC_STAT_AREA) <= options.max_hole_fraction * area)
      hair.setTo(255, holes == c);
  }
  hair.setTo(0, face);

  // Back to S × S: blurred bilinear up-sampling, threshold ½.
  cv::Mat soft, big;
  hair.convertTo(soft, CV_32F, 1.0 / 255.0);
  if (w < s) {
    cv::GaussianBlur(soft, soft, cv::Size(0, 0), 0.7);
    cv::resize(soft, big, cv::Size(s, s), 0, 0, cv::INTER_LINEAR);
  } else {
    big = soft;
  }
  std::vector<uint8_t> mask(n);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      mask[i] = big.at<float>(v, u) >= 0.5f && (coverage.empty() || coverage[i]);
    }
  if (seeds) {
    cv::Mat big_labels;
    cv::resize(labels, big_labels, cv::Size(s, s), 0, 0, cv::INTER_NEAREST);
    seeds->size = s;
    seeds->labels.assign(big_labels.data, big_labels.data + n);
  }
  return mask;
}

}  // namespace hairgan
