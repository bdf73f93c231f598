#include "hairgan/photo/hair_mask.h"

#include <Eigen/Dense>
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

// A Gaussian colour model (CIE L*a*b*, OpenCV's float scale: L in [0, 100]).
struct ColourModel {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity();
  int count = 0;
  double Distance2(const cv::Vec3f& c) const {
    const Eigen::Vector3d d = Eigen::Vector3d(c[0], c[1], c[2]) - mean;
    return d.dot(inverse * d);
  }
};

// Fits the model to the samples, after dropping the farthest quarter from the per-channel median
// (landmark dots drawn on a face, eyelashes, shadows). `floor` is added to the variances (so a
// flat patch does not make every other shade "far").
ColourModel FitColour(std::vector<cv::Vec3f> samples, double floor) {
  ColourModel m;
  if (samples.size() < 8) return m;
  Eigen::Vector3d median;
  for (int c = 0; c < 3; ++c) {
    std::vector<float> channel;
    for (const cv::Vec3f& v : samples) channel.push_back(v[c]);
    std::nth_element(channel.begin(), channel.begin() + channel.size() / 2, channel.end());
    median[c] = channel[channel.size() / 2];
  }
  std::sort(samples.begin(), samples.end(), [&](const cv::Vec3f& a, const cv::Vec3f& b) {
    return (Eigen::Vector3d(a[0], a[1], a[2]) - median).squaredNorm() <
           (Eigen::Vector3d(b[0], b[1], b[2]) - median).squaredNorm();
  });
  samples.resize(samples.size() * 3 / 4);
  for (const cv::Vec3f& v : samples) m.mean += Eigen::Vector3d(v[0], v[1], v[2]);
  m.mean /= samples.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const cv::Vec3f& v : samples) {
    const Eigen::Vector3d d = Eigen::Vector3d(v[0], v[1], v[2]) - m.mean;
    cov += d * d.transpose();
  }
  cov /= samples.size();
  cov += floor * Eigen::Matrix3d::Identity();
  m.inverse = cov.inverse();
  m.count = static_cast<int>(samples.size());
  return m;
}

cv::Mat FilledHull(const std::vector<Vector2d>& points, int w) {
  std::vector<cv::Point> p, hull;
  for (const Vector2d& q : points) p.emplace_back(std::lround(q.x()), std::lround(q.y()));
  cv::convexHull(p, hull);
  cv::Mat out = cv::Mat::zeros(w, w, CV_8U);
  cv::fillConvexPoly(out, hull, cv::Scalar(255));
  return out;
}

// Gabor cue: within face_margin_m of the face, above the eyes (height > 0) and below crown_h,
// drops the "hair" of `hair` (w × w, 255 = hair) whose strand texture (1-iteration orientation
// confidence of `small_rgb`, averaged over texture_radius_m) is under texture_ratio × its median
// over `seed` (the crown): bare forehead and temples, whose colour is often close to blond or
// light brown hair. `metres_per_px` is the work image's pixel size.
void DropUntexturedNearFace(const HairMaskOptions& options, const cv::Mat& small_rgb,
                            const cv::Mat& seed, const cv::Mat& face, const cv::Mat& height,
                            double crown_h, double metres_per_px, cv::Mat* hair) {
  const int w = small_rgb.rows;
  Image small_image(w, w, 3);
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w * 3; ++u)
      small_image.pixels[static_cast<size_t>(v) * w * 3 + u] = small_rgb.ptr<float>(v)[u];
  OrientOptions texture_options;
  texture_options.iterations = 1;
  const OrientationField field = EstimateOrientation(texture_options, small_image);
  cv::Mat texture(w, w, CV_32F, const_cast<float*>(field.confidence.data()));
  const int r =
      std::max(1, static_cast<int>(std::lround(options.texture_radius_m / metres_per_px)));
  cv::Mat local;
  cv::blur(texture, local, cv::Size(2 * r + 1, 2 * r + 1));
  std::vector<float> crown_values;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (seed.at<uint8_t>(v, u)) crown_values.push_back(local.at<float>(v, u));
  std::nth_element(crown_values.begin(), crown_values.begin() + crown_values.size() / 2,
                   crown_values.end());
  const float reference = crown_values[crown_values.size() / 2];
  cv::Mat near_face;
  cv::dilate(face, near_face, Disk(options.face_margin_m / metres_per_px));
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (near_face.at<uint8_t>(v, u) && hair->at<uint8_t>(v, u) && height.at<double>(v, u) > 0 &&
          height.at<double>(v, u) < crown_h &&
          local.at<float>(v, u) < options.texture_ratio * reference)
        hair->at<uint8_t>(v, u) = 0;
}

// Keeps the 8-connected components of `hair` (w × w, 255 = hair) that touch `seed`, then fills
// the holes (4-connected, not touching the border) up to max_hole_fraction of the hair's area.
void KeepSeededComponentsAndFillHoles(const cv::Mat& seed, double max_hole_fraction,
                                      cv::Mat* hair) {
  const int w = hair->rows;
  cv::Mat components;
  const int count = cv::connectedComponents(*hair, components, 8, CV_32S);
  std::vector<uint8_t> keep(count, 0);
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (seed.at<uint8_t>(v, u)) keep[components.at<int>(v, u)] = 1;
  keep[0] = 0;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      hair->at<uint8_t>(v, u) =
          (hair->at<uint8_t>(v, u) && keep[components.at<int>(v, u)]) ? 255 : 0;
  const int area = cv::countNonZero(*hair);
  cv::Mat holes, stats, centroids;
  const int hole_count = cv::connectedComponentsWithStats(255 - *hair, holes, stats, centroids, 4);
  for (int c = 1; c < hole_count; ++c) {
    const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
    const int cw = stats.at<int>(c, cv::CC_STAT_WIDTH), ch = stats.at<int>(c, cv::CC_STAT_HEIGHT);
    const bool border = x == 0 || y == 0 || x + cw == w || y + ch == w;
    if (!border && stats.at<int>(c, cv::CC_STAT_AREA) <= max_hole_fraction * area)
      hair->setTo(255, holes == c);
  }
}

// The hair mask bounded by the person matte (the header comment's method).
std::vector<uint8_t> PersonHairMask(const HairMaskOptions& options, const Image& aligned,
                                    const std::vector<Vector2d>& aligned_landmarks,
                                    const std::vector<float>& bust_depth,
                                    const std::vector<uint8_t>& coverage,
                                    const std::vector<float>& person, HairMaskSeeds* seeds,
                                    std::vector<std::string>* warnings) {
  const int s = aligned.width;
  const size_t n = static_cast<size_t>(s) * s;
  CheckArgument(person.size() == n, "EstimateHairMask: the person matte must be S × S");
  const int w = std::min(options.work_size, s);
  const double k = static_cast<double>(w) / s;
  const double mpp = ModelBox::Size().x() / w;
  auto px = [&](double metres) { return metres / mpp; };
  auto warn = [&](const std::string& text) {
    if (warnings) warnings->push_back(text);
  };

  cv::Mat rgb(s, s, CV_32FC3, const_cast<float*>(aligned.pixels.data()));
  cv::Mat small_rgb, bgr8, lab;
  cv::resize(rgb, small_rgb, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  small_rgb.convertTo(bgr8, CV_8UC3, 255.0);
  cv::cvtColor(bgr8, bgr8, cv::COLOR_RGB2BGR);
  cv::cvtColor(small_rgb, lab, cv::COLOR_RGB2Lab);
  cv::Mat person_full(s, s, CV_32F, const_cast<float*>(person.data())), matte;
  cv::resize(person_full, matte, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  const cv::Mat in_person = matte >= options.person_threshold;
  const cv::Mat small_cover =
      coverage.empty() ? cv::Mat(w, w, CV_8U, cv::Scalar(255)) : ShrinkBinary(coverage, s, w);

  // Landmarks, eye line, "up", heights and offsets across the face (metres).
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
  const Vector2d face_centre = 0.5 * (l[0] + l[16]);
  auto across_m = [&](const Vector2d& p) { return (p - face_centre).dot(across) * mpp; };
  const double face_width_m = (l[16] - l[0]).norm() * mpp;

  // The face: hull of the jaw and the brows (moved brow_drop towards the eyes), shrunk.
  std::vector<Vector2d> face_points(l.begin(), l.begin() + 17);
  for (int i = landmarks68::kBrowBegin; i < landmarks68::kBrowEnd; ++i)
    face_points.push_back(l[i] - options.brow_drop * (l[i] - eye_mid).dot(up) * up);
  cv::Mat face = FilledHull(face_points, w);
  cv::erode(face, face, Disk(options.face_shrink * face_width_m / mpp));

  // Skin colour: the cheeks under the eyes and the nose.
  cv::Mat skin_area = FilledHull({l[1], l[3], l[48], l[31], l[40], l[41]}, w) |
                      FilledHull({l[15], l[13], l[54], l[35], l[47], l[46]}, w) |
                      FilledHull({l[28], l[31], l[33], l[35]}, w);
  std::vector<cv::Vec3f> skin_samples;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (skin_area.at<uint8_t>(v, u) && small_cover.at<uint8_t>(v, u))
        skin_samples.push_back(lab.at<cv::Vec3f>(v, u));
  ColourModel skin = FitColour(skin_samples, options.colour_variance_floor);
  // The forehead strip above the inner brows is skin too when its colour is near the cheeks'
  // (not under a fringe): then it joins the model, whose lightness range widens to the
  // forehead's (often lighter, shinier).
  {
    const Vector2d lift = up * px(options.forehead_strip_m);
    cv::Mat strip = FilledHull({l[19], l[24], l[24] + lift, l[19] + lift}, w);
    strip &= ~FilledHull(face_points, w);
    std::vector<cv::Vec3f> forehead;
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (strip.at<uint8_t>(v, u) && small_cover.at<uint8_t>(v, u))
          forehead.push_back(lab.at<cv::Vec3f>(v, u));
    const ColourModel forehead_model = FitColour(forehead, options.colour_variance_floor);
    if (skin.count > 0 && forehead_model.count > 0 &&
        (forehead_model.mean - skin.mean).norm() < options.forehead_delta_e) {
      skin_samples.insert(skin_samples.end(), forehead.begin(), forehead.end());
      skin = FitColour(skin_samples, options.colour_variance_floor);
    }
  }
  cv::Mat height(w, w, CV_64F), skin_like = cv::Mat::zeros(w, w, CV_8U);
  double h_top = h_brow;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const Vector2d p(u + 0.5, v + 0.5);
      const double h = height_m(p);
      height.at<double>(v, u) = h;
      if (in_person.at<uint8_t>(v, u) && std::abs(across_m(p)) < 0.5 * face_width_m)
        h_top = std::max(h_top, h);
      if (skin.count > 0 &&
          skin.Distance2(lab.at<cv::Vec3f>(v, u)) < options.skin_distance * options.skin_distance)
        skin_like.at<uint8_t>(v, u) = 255;
    }
  // Skin connected to the face within skin_reach_m: forehead, temples, ears, neck.
  cv::Mat near_face;
  cv::dilate(face, near_face, Disk(px(options.skin_reach_m)));
  cv::Mat face_skin = skin_like & near_face;

  // Distance from the head: the posed bust's silhouette above the chin.
  std::vector<uint8_t> sil_full(n);
  for (size_t i = 0; i < n; ++i) sil_full[i] = bust_depth[i] > 0;
  cv::Mat head = ShrinkBinary(sil_full, s, w);
  head.setTo(0, height <= h_chin);
  cv::Mat head_distance;
  cv::distanceTransform(255 - head, head_distance, cv::DIST_L2, 5);

  // Seeds.
  const double crown_h = h_brow + options.crown_fraction * (h_top - h_brow);
  cv::Mat labels(w, w, CV_8U, cv::Scalar(cv::GC_PR_BGD));
  cv::Mat crown = cv::Mat::zeros(w, w, CV_8U);
  const double jaw_half = 0.5 * face_width_m;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const Vector2d p(u + 0.5, v + 0.5);
      const double h = height.at<double>(v, u);
      uint8_t& label = labels.at<uint8_t>(v, u);
      const double reach = head_distance.at<float>(v, u) * mpp;
      const bool inside = in_person.at<uint8_t>(v, u) &&
                          reach <= options.max_hair_reach_m * (h > h_chin ? 1.0 : 1.5);
      if (!inside) {
        label = cv::GC_BGD;
        continue;
      }
      label = h > h_chin ? cv::GC_PR_FGD : cv::GC_PR_BGD;
      if (skin_like.at<uint8_t>(v, u)) label = cv::GC_PR_BGD;
      if (h > crown_h && !skin_like.at<uint8_t>(v, u)) crown.at<uint8_t>(v, u) = 255;
      const bool neck = h < h_chin && std::abs(across_m(p)) < options.neck_fraction * jaw_half;
      if (neck || face.at<uint8_t>(v, u) || face_skin.at<uint8_t>(v, u) ||
          !small_cover.at<uint8_t>(v, u))
        label = cv::GC_BGD;
    }
  cv::erode(crown, crown, Disk(px(options.crown_erode_m)));
  crown &= in_person;
  // Beside the face, between the mouth and the brows, inside the person and not skin: hair (the
  // ears are skin; the background is outside the person).
  cv::Mat sides = cv::Mat::zeros(w, w, CV_8U), person_core;
  cv::erode(in_person, person_core, Disk(px(options.crown_erode_m)));
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const double h = height.at<double>(v, u);
      if (person_core.at<uint8_t>(v, u) && !skin_like.at<uint8_t>(v, u) &&
          labels.at<uint8_t>(v, u) != cv::GC_BGD && h < h_brow && h > 0.5 * h_chin &&
          std::abs(across_m({u + 0.5, v + 0.5})) > 0.5 * face_width_m)
        sides.at<uint8_t>(v, u) = 255;
    }
  if (cv::countNonZero(crown) == 0) {
    warn(
        "no hair-coloured crown found above the brows (bald head, headwear, or hair of the skin's "
        "colour?): the hair mask is a guess; check mask.png or give --mask");
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (in_person.at<uint8_t>(v, u) && height.at<double>(v, u) > crown_h)
          crown.at<uint8_t>(v, u) = 255;
    if (cv::countNonZero(crown) == 0)
      throw InvalidArgument(
          "EstimateHairMask: the person matte has nothing above the brows; give a hair mask "
          "instead");
  }
  labels.setTo(cv::GC_FGD, crown);
  if (options.side_seeds) labels.setTo(cv::GC_FGD, sides);

  // The background's colours stay out of GrabCut's models: outside the person the image is one
  // flat colour (no hair, skin or cloth has it), so the background model learns the face, skin and
  // clothes, and dark hair is not lost to a dark background.
  cv::Mat inside_only = bgr8.clone();
  inside_only.setTo(cv::Scalar(255, 0, 255), ~in_person);
  cv::Mat cut = labels.clone(), bgd_model, fgd_model;
  cv::grabCut(inside_only, cut, cv::Rect(), bgd_model, fgd_model, options.grabcut_iterations,
              cv::GC_INIT_WITH_MASK);
  cv::Mat hair =
      ((cut == cv::GC_FGD) | (cut == cv::GC_PR_FGD)) & in_person & (labels != cv::GC_BGD);
  hair.setTo(0, face | face_skin);
  // Gabor cue (as without the matte): next to the face and above the eyes, below the crown, drop
  // "hair" without the crown's strand texture (bare forehead and temples).
  if (options.texture_ratio > 0)
    DropUntexturedNearFace(options, small_rgb, crown, face, height, crown_h, mpp, &hair);
  // Components touching the crown, small holes filled.
  KeepSeededComponentsAndFillHoles(crown, options.max_hole_fraction, &hair);
  hair.setTo(0, face | ~in_person);

  // Doubts.
  {
    int edge = 0;
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u) {
        if (!hair.at<uint8_t>(v, u)) continue;
        const bool at_edge = u == 0 || v == 0 || u == w - 1 || v == w - 1 ||
                             !small_cover.at<uint8_t>(std::max(v - 1, 0), u) ||
                             !small_cover.at<uint8_t>(std::min(v + 1, w - 1), u) ||
                             !small_cover.at<uint8_t>(v, std::max(u - 1, 0)) ||
                             !small_cover.at<uint8_t>(v, std::min(u + 1, w - 1));
        edge += at_edge;
      }
    if (edge > options.border_warning_fraction * w)
      warn("the hair reaches the edge of the photo or of the aligned image (" +
           std::to_string(edge) + " work pixels): hair outside it is missing from the mask");
    const double face_area = cv::countNonZero(FilledHull(face_points, w));
    const double fraction = cv::countNonZero(hair) / std::max(1.0, face_area);
    char text[200];
    if (fraction < options.min_hair_to_face || fraction > options.max_hair_to_face) {
      std::snprintf(text, sizeof text,
                    "the hair mask is %.2f times the face's area, outside the usual %.2f .. %.2f: "
                    "check mask.png",
                    fraction, options.min_hair_to_face, options.max_hair_to_face);
      warn(text);
    }
    // Headwear: the crown's colour far from the hair's at the sides of the face.
    std::vector<cv::Vec3f> top, sides;
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u) {
        if (!hair.at<uint8_t>(v, u)) continue;
        const double h = height.at<double>(v, u);
        if (h > crown_h) top.push_back(lab.at<cv::Vec3f>(v, u));
        if (h < h_brow && h > 0.5 * h_chin &&
            std::abs(across_m({u + 0.5, v + 0.5})) > 0.4 * face_width_m)
          sides.push_back(lab.at<cv::Vec3f>(v, u));
      }
    const ColourModel top_model = FitColour(top, 1.0), side_model = FitColour(sides, 1.0);
    const int min_count = static_cast<int>(std::lround(px(0.01) * px(0.01)));
    if (top_model.count > min_count && side_model.count > min_count) {
      const double delta = (top_model.mean - side_model.mean).norm();
      if (delta > options.headwear_delta_e) {
        std::snprintf(
            text, sizeof text,
            "headwear suspected: the top of the head (L*a*b* %.0f %.0f %.0f) differs from "
            "the hair beside the face (%.0f %.0f %.0f) by ΔE %.0f; a hat is taken as "
            "hair: check mask.png or give --mask",
            top_model.mean[0], top_model.mean[1], top_model.mean[2], side_model.mean[0],
            side_model.mean[1], side_model.mean[2], delta);
        warn(text);
      }
    }
  }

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
      mask[i] = big.at<float>(v, u) >= 0.5f && (coverage.empty() || coverage[i]) &&
                person[i] >= options.person_threshold;
    }
  if (seeds) {
    cv::Mat big_labels;
    cv::resize(labels, big_labels, cv::Size(s, s), 0, 0, cv::INTER_NEAREST);
    seeds->size = s;
    seeds->labels.assign(big_labels.data, big_labels.data + n);
  }
  return mask;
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
  CheckArgument(person_threshold > 0 && person_threshold < 1,
                "mask person_threshold must be in (0, 1)");
  CheckArgument(skin_distance >= 0 && skin_reach_m >= 0 && colour_variance_floor >= 0,
                "mask skin_distance, skin_reach_m, colour_variance_floor must be ≥ 0");
  CheckArgument(neck_fraction >= 0 && neck_fraction <= 1, "mask neck_fraction must be in [0, 1]");
  CheckArgument(border_warning_fraction >= 0 && headwear_delta_e > 0 && min_hair_to_face >= 0 &&
                    max_hair_to_face > min_hair_to_face,
                "mask warning thresholds: border_warning_fraction ≥ 0, headwear_delta_e > 0, "
                "0 ≤ min_hair_to_face < max_hair_to_face");
}

std::vector<uint8_t> EstimateHairMask(const HairMaskOptions& options, const Image& aligned,
                                      const std::vector<Vector2d>& aligned_landmarks,
                                      const std::vector<float>& bust_depth,
                                      const std::vector<uint8_t>& coverage, HairMaskSeeds* seeds,
                                      const std::vector<float>& person,
                                      std::vector<std::string>* warnings) {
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
  if (!person.empty())
    return PersonHairMask(options, aligned, aligned_landmarks, bust_depth, coverage, person, seeds,
                          warnings);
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
  if (options.texture_ratio > 0)
    DropUntexturedNearFace(options, small_rgb, labels == cv::GC_FGD, face, height, crown_h, mpp,
                           &hair);
  // Components touching the definite hair, small holes filled.
  KeepSeededComponentsAndFillHoles(labels == cv::GC_FGD, options.max_hole_fraction, &hair);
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
