#include "hairgan/photo/hair_mask.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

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
  double Distance(const cv::Vec3f& c) const { return std::sqrt(Distance2(c)); }  // Mahalanobis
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

// Colour clusters (CIE L*a*b*, OpenCV's float scale), each a Gaussian: a colour belongs to the
// set when it lies within a few Mahalanobis units of one of them (a cap of black, white and gold,
// hair with highlights), which one Gaussian over all of them would not say.
class ColourClusters {
 public:
  // k-means started from samples at evenly spaced lightness quantiles (deterministic), 8 rounds,
  // then one Gaussian per cluster with `floor` added to its variances. At most one cluster per
  // 20 samples; empty without samples. At most 8000 samples are used (evenly spaced).
  static ColourClusters Fit(const std::vector<cv::Vec3f>& samples, int k, double floor) {
    ColourClusters m;
    std::vector<Eigen::Vector3d> x;
    const size_t step = std::max<size_t>(1, samples.size() / 8000);
    for (size_t i = 0; i < samples.size(); i += step)
      x.emplace_back(samples[i][0], samples[i][1], samples[i][2]);
    k = std::min(k, static_cast<int>(x.size() / 20));
    if (k < 1) return m;
    std::vector<size_t> order(x.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a][0] < x[b][0]; });
    std::vector<Eigen::Vector3d> centre(k);
    for (int j = 0; j < k; ++j) centre[j] = x[order[(2 * j + 1) * x.size() / (2 * k)]];
    std::vector<int> label(x.size(), 0);
    for (int round = 0; round < 8; ++round) {
      for (size_t i = 0; i < x.size(); ++i) {
        double best = 1e300;
        for (int j = 0; j < k; ++j) {
          const double d = (x[i] - centre[j]).squaredNorm();
          if (d < best) best = d, label[i] = j;
        }
      }
      std::vector<Eigen::Vector3d> sum(k, Eigen::Vector3d::Zero());
      std::vector<int> count(k, 0);
      for (size_t i = 0; i < x.size(); ++i) sum[label[i]] += x[i], ++count[label[i]];
      for (int j = 0; j < k; ++j)
        if (count[j] > 0) centre[j] = sum[j] / count[j];
    }
    for (int j = 0; j < k; ++j) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      int count = 0;
      for (size_t i = 0; i < x.size(); ++i)
        if (label[i] == j) mean += x[i], ++count;
      if (count < 4) continue;
      mean /= count;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (size_t i = 0; i < x.size(); ++i)
        if (label[i] == j) cov += (x[i] - mean) * (x[i] - mean).transpose();
      cov = cov / count + floor * Eigen::Matrix3d::Identity();
      Part p;
      p.mean = mean;
      p.inverse = cov.inverse();
      m.parts_.push_back(p);
    }
    return m;
  }
  bool empty() const { return parts_.empty(); }
  // The smallest Mahalanobis distance to a cluster's mean (huge when empty).
  double Distance(const cv::Vec3f& c) const {
    const Eigen::Vector3d x(c[0], c[1], c[2]);
    double best = 1e300;
    for (const Part& p : parts_) best = std::min(best, (x - p.mean).dot(p.inverse * (x - p.mean)));
    return std::sqrt(best);
  }

 private:
  struct Part {
    Eigen::Vector3d mean;
    Eigen::Matrix3d inverse;
  };
  std::vector<Part> parts_;
};

// The centres of the two eyes (landmarks 36–41 and 42–47), in the landmarks' pixels.
std::pair<Vector2d, Vector2d> EyeCentres(const std::vector<Vector2d>& l) {
  Vector2d eye_a = Vector2d::Zero(), eye_b = Vector2d::Zero();
  for (int i = 36; i < 42; ++i) eye_a += l[i] / 6.0;
  for (int i = 42; i < 48; ++i) eye_b += l[i] / 6.0;
  return {eye_a, eye_b};
}

// The options' lengths (fields ending in _m) are metres on a face whose eyes lie
// reference_iod_m apart; this is the factor that takes them to the aligned photo's face: its
// interocular distance in model space (eye centres of landmarks 36–41 and 42–47) over that.
// Aligned faces take the bust's proportions, so the lengths follow the bust.
double FaceScale(const HairMaskOptions& options, const std::vector<Vector2d>& aligned_landmarks,
                 int s) {
  const auto [eye_a, eye_b] = EyeCentres(aligned_landmarks);
  const double iod_m = (eye_b - eye_a).norm() * ModelBox::Size().x() / s;
  return iod_m / options.reference_iod_m;
}

// HairMaskOptions::outside_band_m: continues `mask` (S × S bytes) outside the photo (coverage 0)
// over the posed bust's head above the chin, grown by outside_band_m, when enough of the photo
// edge beside that head is hair. Returns the pixels added.
int ContinueHairOutsidePhoto(const HairMaskOptions& options,
                             const std::vector<Vector2d>& aligned_landmarks,
                             const std::vector<float>& bust_depth,
                             const std::vector<uint8_t>& coverage, std::vector<uint8_t>* mask) {
  const int s = static_cast<int>(std::lround(std::sqrt(static_cast<double>(bust_depth.size()))));
  if (coverage.empty() || options.outside_band_m <= 0) return 0;
  const double mpp = ModelBox::Size().x() / s / FaceScale(options, aligned_landmarks, s);
  const auto [eye_a, eye_b] = EyeCentres(aligned_landmarks);
  const Vector2d eye_mid = 0.5 * (eye_a + eye_b), across = (eye_b - eye_a).normalized();
  Vector2d up(across.y(), -across.x());
  if (up.y() > 0) up = -up;
  const double chin = (aligned_landmarks[8] - eye_mid).dot(up);
  cv::Mat head(s, s, CV_8U, cv::Scalar(0)), outside(s, s, CV_8U, cv::Scalar(0));
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      if (bust_depth[i] > 0 && (Vector2d(u + 0.5, v + 0.5) - eye_mid).dot(up) > chin)
        head.at<uint8_t>(v, u) = 255;
      if (!coverage[i]) outside.at<uint8_t>(v, u) = 255;
    }
  cv::dilate(head, head, Disk(options.outside_band_m / mpp));
  // The photo's edge beside the head: covered pixels of the grown head within `reach` of the
  // uncovered ones (the mask stops a pixel or two short of the edge: the matte's and the mask's
  // bilinear warps blend the photo with the outside there; 2 work pixels).
  const int reach = 2 * std::max(1, s / std::min(options.work_size, s));
  cv::Mat next_to_outside;
  cv::dilate(outside, next_to_outside,
             cv::getStructuringElement(cv::MORPH_RECT, {2 * reach + 1, 2 * reach + 1}));
  int edge = 0, hair_edge = 0;
  cv::Mat seeds(s, s, CV_8U, cv::Scalar(0));
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      if (!coverage[i] || !head.at<uint8_t>(v, u) || !next_to_outside.at<uint8_t>(v, u)) continue;
      ++edge;
      if ((*mask)[i]) ++hair_edge, seeds.at<uint8_t>(v, u) = 255;
    }
  if (hair_edge == 0 || hair_edge < options.outside_min_fraction * edge) return 0;
  // The components of the grown head outside the photo or within `reach` of it (which joins the
  // seeds to it) that hold a seed.
  const cv::Mat region = head & (outside | next_to_outside);
  cv::Mat components;
  const int count = cv::connectedComponents(region, components, 8, CV_32S);
  std::vector<uint8_t> keep(count, 0);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      if (seeds.at<uint8_t>(v, u)) keep[components.at<int>(v, u)] = 1;
  int added = 0;
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      if (!coverage[i] && head.at<uint8_t>(v, u) && keep[components.at<int>(v, u)] && !(*mask)[i])
        (*mask)[i] = 1, ++added;
    }
  return added;
}

// The work image (w × w, at most work_size) and the face's geometry that the stages of
// PersonHairMask read: heights and offsets across the face are metres of the options' face
// (FaceScale), "up" is perpendicular to the eye line.
struct MaskFrame {
  int w = 0;
  double mpp = 0;          // metres per work pixel
  cv::Mat small_rgb, lab;  // the aligned photo: RGB float, L*a*b* float
  cv::Mat in_person;       // matte ≥ person_threshold
  // GrabCut's image: the photo's BGR bytes inside the person and one flat colour (magenta) outside,
  // which no hair, skin or cloth has, so the background model learns the face, skin and clothes
  // and dark hair is not lost to a dark background.
  cv::Mat grabcut_image;
  cv::Mat small_cover;      // inside the photo
  std::vector<Vector2d> l;  // the landmarks in work pixels
  Vector2d eye_mid, up;
  double h_brow = 0, h_chin = 0, h_top = 0, crown_h = 0;  // heights over the eye line (m)
  double face_width_m = 0, jaw_half = 0;
  cv::Mat face_outline, face;  // the hull of jaw and brows; shrunk
  cv::Mat height, off_centre;  // per pixel: height (m), distance from the face's centre line (m)

  double Px(double metres) const { return metres / mpp; }
  std::vector<cv::Vec3f> SamplesOf(const cv::Mat& where) const {
    std::vector<cv::Vec3f> out;
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (where.at<uint8_t>(v, u) && small_cover.at<uint8_t>(v, u))
          out.push_back(lab.at<cv::Vec3f>(v, u));
    return out;
  }
};

MaskFrame MakeMaskFrame(const HairMaskOptions& options, const Image& aligned,
                        const std::vector<Vector2d>& aligned_landmarks,
                        const std::vector<uint8_t>& coverage, const std::vector<float>& person) {
  const int s = aligned.width;
  MaskFrame f;
  f.w = std::min(options.work_size, s);
  const int w = f.w;
  const double k = static_cast<double>(w) / s;
  f.mpp = ModelBox::Size().x() / w / FaceScale(options, aligned_landmarks, s);
  cv::Mat rgb(s, s, CV_32FC3, const_cast<float*>(aligned.pixels.data()));
  cv::resize(rgb, f.small_rgb, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  f.small_rgb.convertTo(f.grabcut_image, CV_8UC3, 255.0);
  cv::cvtColor(f.grabcut_image, f.grabcut_image, cv::COLOR_RGB2BGR);
  cv::cvtColor(f.small_rgb, f.lab, cv::COLOR_RGB2Lab);
  cv::Mat person_full(s, s, CV_32F, const_cast<float*>(person.data())), matte;
  cv::resize(person_full, matte, cv::Size(w, w), 0, 0, cv::INTER_AREA);
  f.in_person = matte >= options.person_threshold;
  f.grabcut_image.setTo(cv::Scalar(255, 0, 255), ~f.in_person);
  f.small_cover =
      coverage.empty() ? cv::Mat(w, w, CV_8U, cv::Scalar(255)) : ShrinkBinary(coverage, s, w);

  f.l.resize(aligned_landmarks.size());
  for (size_t i = 0; i < f.l.size(); ++i) f.l[i] = aligned_landmarks[i] * k;
  const std::vector<Vector2d>& l = f.l;
  const auto [eye_a, eye_b] = EyeCentres(l);
  f.eye_mid = 0.5 * (eye_a + eye_b);
  const Vector2d across = (eye_b - eye_a).normalized();
  f.up = Vector2d(across.y(), -across.x());
  if (f.up.y() > 0) f.up = -f.up;
  auto height_m = [&](const Vector2d& p) { return (p - f.eye_mid).dot(f.up) * f.mpp; };
  f.h_brow = -1e9;
  for (int i = landmarks68::kBrowBegin; i < landmarks68::kBrowEnd; ++i)
    f.h_brow = std::max(f.h_brow, height_m(l[i]));
  f.h_chin = height_m(l[8]);
  const Vector2d face_centre = 0.5 * (l[0] + l[16]);
  auto across_m = [&](const Vector2d& p) { return (p - face_centre).dot(across) * f.mpp; };
  f.face_width_m = (l[16] - l[0]).norm() * f.mpp;
  f.jaw_half = 0.5 * f.face_width_m;

  // The face: hull of the jaw and the brows (moved brow_drop towards the eyes), shrunk.
  std::vector<Vector2d> face_points(l.begin(), l.begin() + 17);
  for (int i = landmarks68::kBrowBegin; i < landmarks68::kBrowEnd; ++i)
    face_points.push_back(l[i] - options.brow_drop * (l[i] - f.eye_mid).dot(f.up) * f.up);
  f.face_outline = FilledHull(face_points, w);
  cv::erode(f.face_outline, f.face, Disk(options.face_shrink * f.face_width_m / f.mpp));

  f.height = cv::Mat(w, w, CV_64F);
  cv::Mat across_map(w, w, CV_64F);
  f.h_top = f.h_brow;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const Vector2d p(u + 0.5, v + 0.5);
      f.height.at<double>(v, u) = height_m(p);
      across_map.at<double>(v, u) = across_m(p);
      if (f.in_person.at<uint8_t>(v, u) && std::abs(across_m(p)) < 0.5 * f.face_width_m)
        f.h_top = std::max(f.h_top, height_m(p));
    }
  f.crown_h = f.h_brow + options.crown_fraction * (f.h_top - f.h_brow);
  f.off_centre = cv::abs(across_map);
  return f;
}

// The skin's colour: the cheeks under the eyes and the nose, and the forehead strip above the
// inner brows too when its mean colour is near the cheeks' (not under a fringe): then it joins
// the model, whose lightness range widens to the forehead's (often lighter, shinier).
ColourModel FitSkin(const HairMaskOptions& options, const MaskFrame& f) {
  const std::vector<Vector2d>& l = f.l;
  const cv::Mat skin_area = FilledHull({l[1], l[3], l[48], l[31], l[40], l[41]}, f.w) |
                            FilledHull({l[15], l[13], l[54], l[35], l[47], l[46]}, f.w) |
                            FilledHull({l[28], l[31], l[33], l[35]}, f.w);
  std::vector<cv::Vec3f> skin_samples = f.SamplesOf(skin_area);
  ColourModel skin = FitColour(skin_samples, options.colour_variance_floor);
  const Vector2d lift = f.up * f.Px(options.forehead_strip_m);
  cv::Mat strip = FilledHull({l[19], l[24], l[24] + lift, l[19] + lift}, f.w);
  strip &= ~f.face_outline;
  const std::vector<cv::Vec3f> forehead = f.SamplesOf(strip);
  const ColourModel forehead_model = FitColour(forehead, options.colour_variance_floor);
  if (skin.count > 0 && forehead_model.count > 0 &&
      (forehead_model.mean - skin.mean).norm() < options.forehead_delta_e) {
    skin_samples.insert(skin_samples.end(), forehead.begin(), forehead.end());
    skin = FitColour(skin_samples, options.colour_variance_floor);
  }
  return skin;
}

// Where hair may be: the person inside the photo, within reach of the head (the posed bust's
// silhouette above the chin; 1.5 × the reach below it).
cv::Mat HairReach(const HairMaskOptions& options, const MaskFrame& f,
                  const std::vector<float>& bust_depth) {
  const int w = f.w;
  const int s = static_cast<int>(std::lround(std::sqrt(static_cast<double>(bust_depth.size()))));
  std::vector<uint8_t> sil_full(bust_depth.size());
  for (size_t i = 0; i < sil_full.size(); ++i) sil_full[i] = bust_depth[i] > 0;
  cv::Mat head = ShrinkBinary(sil_full, s, w);
  head.setTo(0, f.height <= f.h_chin);
  cv::Mat head_distance;
  cv::distanceTransform(255 - head, head_distance, cv::DIST_L2, 5);
  cv::Mat inside = cv::Mat::zeros(w, w, CV_8U);
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const double reach = head_distance.at<float>(v, u) * f.mpp;
      if (f.in_person.at<uint8_t>(v, u) && f.small_cover.at<uint8_t>(v, u) &&
          reach <= options.max_hair_reach_m * (f.height.at<double>(v, u) > f.h_chin ? 1.0 : 1.5))
        inside.at<uint8_t>(v, u) = 255;
    }
  return inside;
}

// The first cut's GrabCut labels (cv::GC_*; the header comment's seeds), the crown not yet set.
cv::Mat GrabCutLabels(const HairMaskOptions& options, const MaskFrame& f, const cv::Mat& inside,
                      const cv::Mat& skin_like, const cv::Mat& face_skin,
                      const ColourClusters& crown_colours, const ColourModel& skin) {
  const double long_hair_h = f.h_chin - options.long_hair_below_chin * f.face_width_m;
  cv::Mat labels(f.w, f.w, CV_8U, cv::Scalar(cv::GC_BGD));
  for (int v = 0; v < f.w; ++v)
    for (int u = 0; u < f.w; ++u) {
      if (!inside.at<uint8_t>(v, u)) continue;
      const double h = f.height.at<double>(v, u), a = f.off_centre.at<double>(v, u);
      uint8_t& label = labels.at<uint8_t>(v, u);
      const bool beside_neck = h > long_hair_h && a > options.long_hair_across * f.face_width_m;
      label = h > f.h_chin || beside_neck ? cv::GC_PR_FGD : cv::GC_PR_BGD;
      if (skin_like.at<uint8_t>(v, u)) label = cv::GC_PR_BGD;
      // Nearer the skin's colour than the crown's: probably not hair (a receding forehead
      // lighter or redder than the cheeks, which the skin model alone does not call skin).
      if (label == cv::GC_PR_FGD && !crown_colours.empty() && skin.count > 0) {
        const cv::Vec3f c = f.lab.at<cv::Vec3f>(v, u);
        if (skin.Distance(c) < crown_colours.Distance(c)) label = cv::GC_PR_BGD;
      }
      const bool neck = h < f.h_chin && a < options.neck_fraction * f.jaw_half;
      if (neck || f.face.at<uint8_t>(v, u) || face_skin.at<uint8_t>(v, u)) label = cv::GC_BGD;
    }
  return labels;
}

// GrabCut inside the person (MaskFrame::grabcut_image), then the Gabor cue (texture_seed: its
// reference), the components touching the definite hair, small holes.
cv::Mat CutHair(const HairMaskOptions& options, const MaskFrame& f, const cv::Mat& seed_labels,
                const cv::Mat& texture_seed, const cv::Mat& face_skin) {
  cv::Mat result = seed_labels.clone(), bgd_model, fgd_model;
  cv::grabCut(f.grabcut_image, result, cv::Rect(), bgd_model, fgd_model, options.grabcut_iterations,
              cv::GC_INIT_WITH_MASK);
  cv::Mat hair = ((result == cv::GC_FGD) | (result == cv::GC_PR_FGD)) & f.in_person &
                 (seed_labels != cv::GC_BGD);
  hair.setTo(0, f.face | face_skin);
  if (options.texture_ratio > 0 && cv::countNonZero(texture_seed) > 0)
    DropUntexturedNearFace(options, f.small_rgb, texture_seed, f.face, f.height, f.crown_h, f.mpp,
                           &hair);
  KeepSeededComponentsAndFillHoles(seed_labels == cv::GC_FGD, options.max_hole_fraction, &hair);
  hair.setTo(0, f.face | ~f.in_person);
  return hair;
}

// Headwear: the hair found above the crown level far in colour from the hair beside the face (a
// cap's crown against its band, or a hat against the hair under it). Then the cap — that hair
// above the top of the bare forehead of the crown's colours — is left out, and the hair is sought
// beside the face: the pixels next to its outline, from the chin to lock_above_brows over the
// brows, that are neither of the cap's colours nor skin-coloured (lock_skin_distance) become the
// definite hair of a second cut, which replaces `hair` and `labels`.
void LeaveOutHeadwear(const HairMaskOptions& options, const MaskFrame& f, const cv::Mat& inside,
                      const cv::Mat& crown, const cv::Mat& face_skin,
                      const ColourClusters& crown_colours, const ColourModel& skin,
                      const std::function<void(const std::string&)>& warn, cv::Mat* labels,
                      cv::Mat* hair) {
  const int w = f.w;
  std::vector<cv::Vec3f> top, sides;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      if (!hair->at<uint8_t>(v, u)) continue;
      const double h = f.height.at<double>(v, u);
      if (h > f.crown_h) top.push_back(f.lab.at<cv::Vec3f>(v, u));
      if (h < f.h_brow && h > 0.5 * f.h_chin &&
          f.off_centre.at<double>(v, u) > 0.4 * f.face_width_m)
        sides.push_back(f.lab.at<cv::Vec3f>(v, u));
    }
  const ColourModel top_model = FitColour(top, 1.0), side_model = FitColour(sides, 1.0);
  const int min_count = static_cast<int>(std::lround(f.Px(0.01) * f.Px(0.01)));
  const double delta = (top_model.mean - side_model.mean).norm();
  if (top_model.count <= min_count || side_model.count <= min_count ||
      delta <= options.headwear_delta_e)
    return;
  // The cap's lower edge is the top of the bare forehead on the centre line: the hair beside the
  // face below it (grey locks at the temples, often of the cap band's colour) is not cap.
  double forehead_top = f.h_brow;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u)
      if (face_skin.at<uint8_t>(v, u) && f.off_centre.at<double>(v, u) < 0.15 * f.face_width_m)
        forehead_top = std::max(forehead_top, f.height.at<double>(v, u));
  cv::Mat cap = (*hair | crown) & (f.height > forehead_top);
  if (!crown_colours.empty())
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (cap.at<uint8_t>(v, u) &&
            crown_colours.Distance(f.lab.at<cv::Vec3f>(v, u)) > options.cap_distance)
          cap.at<uint8_t>(v, u) = 0;
  cv::morphologyEx(cap, cap, cv::MORPH_CLOSE, Disk(2));
  cv::dilate(cap, cap, Disk(1));
  const ColourClusters cap_colours = ColourClusters::Fit(f.SamplesOf(cap), 5, 4.0);
  cv::Mat near;
  cv::dilate(f.face_outline, near, Disk(options.lock_band * f.face_width_m / f.mpp));
  const cv::Mat band = near & ~f.face_outline & inside & ~cap &
                       (f.height < f.h_brow + options.lock_above_brows * f.face_width_m) &
                       (f.height > f.h_chin) &
                       (f.off_centre > options.lock_across * f.face_width_m);
  cv::Mat locks = cv::Mat::zeros(w, w, CV_8U);
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      const cv::Vec3f c = f.lab.at<cv::Vec3f>(v, u);
      if (band.at<uint8_t>(v, u) && cap_colours.Distance(c) > options.cap_distance &&
          skin.Distance(c) > options.lock_skin_distance)
        locks.at<uint8_t>(v, u) = 255;
    }
  char text[260];
  std::snprintf(text, sizeof text,
                "headwear suspected: the top of the head (L*a*b* %.0f %.0f %.0f) differs from "
                "the hair beside the face (%.0f %.0f %.0f) by ΔE %.0f; %s: check mask.png or "
                "give --mask",
                top_model.mean[0], top_model.mean[1], top_model.mean[2], side_model.mean[0],
                side_model.mean[1], side_model.mean[2], delta,
                cv::countNonZero(locks) > 0
                    ? "it is left out and the hair sought beside the face"
                    : "no hair found beside the face, so it is taken as hair");
  warn(text);
  if (cv::countNonZero(locks) == 0) return;
  labels->setTo(cv::GC_PR_FGD, *labels == cv::GC_FGD);
  labels->setTo(cv::GC_BGD, cap);
  labels->setTo(cv::GC_FGD, locks);
  *hair = CutHair(options, f, *labels, cv::Mat::zeros(w, w, CV_8U), face_skin);
}

// Hair below the chin (long hair beside the neck) must continue the hair above it: when its mean
// colour is farther than long_hair_delta_e from that of the hair above the chin, it is clothes
// grown from a seed beside the jaw (a dark uniform under short hair), and is dropped.
void DropClothesBelowChin(const HairMaskOptions& options, const MaskFrame& f, cv::Mat* hair) {
  const cv::Mat below = *hair & (f.height <= f.h_chin);
  const cv::Mat above = *hair & (f.height > f.h_chin);
  if (cv::countNonZero(below) == 0 || cv::countNonZero(above) == 0) return;
  const cv::Scalar lo = cv::mean(f.lab, below), hi = cv::mean(f.lab, above);
  const double delta =
      std::sqrt((lo[0] - hi[0]) * (lo[0] - hi[0]) + (lo[1] - hi[1]) * (lo[1] - hi[1]) +
                (lo[2] - hi[2]) * (lo[2] - hi[2]));
  if (delta > options.long_hair_delta_e) hair->setTo(0, below);
}

// The doubts: warns when the hair is far from the face's usual share; returns the count of hair
// pixels at the edge of the photo or the image when more than border_warning_fraction · w (else
// 0; its warning waits for ContinueHairOutsidePhoto).
int HairAtEdgeAndShareWarning(const HairMaskOptions& options, const MaskFrame& f,
                              const cv::Mat& hair,
                              const std::function<void(const std::string&)>& warn) {
  const int w = f.w;
  int edge = 0;
  for (int v = 0; v < w; ++v)
    for (int u = 0; u < w; ++u) {
      if (!hair.at<uint8_t>(v, u)) continue;
      const bool at_edge = u == 0 || v == 0 || u == w - 1 || v == w - 1 ||
                           !f.small_cover.at<uint8_t>(std::max(v - 1, 0), u) ||
                           !f.small_cover.at<uint8_t>(std::min(v + 1, w - 1), u) ||
                           !f.small_cover.at<uint8_t>(v, std::max(u - 1, 0)) ||
                           !f.small_cover.at<uint8_t>(v, std::min(u + 1, w - 1));
      edge += at_edge;
    }
  const double fraction =
      cv::countNonZero(hair) / std::max(1.0, 1.0 * cv::countNonZero(f.face_outline));
  if (fraction < options.min_hair_to_face || fraction > options.max_hair_to_face) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the hair mask is %.2f times the face's area, outside the usual %.2f .. %.2f: "
                  "check mask.png",
                  fraction, options.min_hair_to_face, options.max_hair_to_face);
    warn(text);
  }
  return edge > options.border_warning_fraction * w ? edge : 0;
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
  const std::function<void(const std::string&)> warn = [&](const std::string& text) {
    if (warnings) warnings->push_back(text);
  };
  const MaskFrame f = MakeMaskFrame(options, aligned, aligned_landmarks, coverage, person);
  const int w = f.w;

  const ColourModel skin = FitSkin(options, f);
  cv::Mat skin_like = cv::Mat::zeros(w, w, CV_8U);
  if (skin.count > 0)
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (skin.Distance(f.lab.at<cv::Vec3f>(v, u)) < options.skin_distance)
          skin_like.at<uint8_t>(v, u) = 255;
  const cv::Mat inside = HairReach(options, f, bust_depth);

  // The crown: non-skin pixels of the person above crown_h, over the head, eroded.
  cv::Mat crown = inside & ~skin_like & (f.height > f.crown_h) &
                  (f.off_centre < options.crown_half_width * f.face_width_m);
  cv::erode(crown, crown, Disk(f.Px(options.crown_erode_m)));
  const ColourClusters crown_colours = ColourClusters::Fit(f.SamplesOf(crown), 3, 4.0);
  // Skin connected to the face within skin_reach_m (forehead, temples, ears, neck) is not hair,
  // unless the crown's colours explain it better than the skin's (a fringe of hair of the skin's
  // colour).
  cv::Mat face_skin;
  cv::dilate(f.face, face_skin, Disk(f.Px(options.skin_reach_m)));
  face_skin &= skin_like;
  if (!crown_colours.empty())
    for (int v = 0; v < w; ++v)
      for (int u = 0; u < w; ++u)
        if (face_skin.at<uint8_t>(v, u)) {
          const cv::Vec3f c = f.lab.at<cv::Vec3f>(v, u);
          if (crown_colours.Distance(c) < skin.Distance(c)) face_skin.at<uint8_t>(v, u) = 0;
        }

  cv::Mat labels = GrabCutLabels(options, f, inside, skin_like, face_skin, crown_colours, skin);
  crown &= labels != cv::GC_BGD;
  if (cv::countNonZero(crown) == 0) {
    warn(
        "no hair-coloured crown found above the brows (bald head, headwear, or hair of the skin's "
        "colour?): the hair mask is a guess; check mask.png or give --mask");
    crown = f.in_person & (f.height > f.crown_h);
    if (cv::countNonZero(crown) == 0)
      throw InvalidArgument(
          "EstimateHairMask: the person matte has nothing above the brows; give a hair mask "
          "instead");
  }
  labels.setTo(cv::GC_FGD, crown);
  cv::Mat hair = CutHair(options, f, labels, crown, face_skin);
  LeaveOutHeadwear(options, f, inside, crown, face_skin, crown_colours, skin, warn, &labels, &hair);
  DropClothesBelowChin(options, f, &hair);
  const int edge_pixels = HairAtEdgeAndShareWarning(options, f, hair, warn);

  // Back to S × S: blurred bilinear up-sampling, threshold ½, inside the person and the photo.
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
  const int continued =
      ContinueHairOutsidePhoto(options, aligned_landmarks, bust_depth, coverage, &mask);
  if (continued > 0)
    warn(
        "the hair reaches the edge of the photo: it is continued outside the photo over the head "
        "(" +
        std::to_string(continued) + " pixels, a guess); check mask.png");
  else if (edge_pixels > 0)
    warn("the hair reaches the edge of the photo or of the aligned image (" +
         std::to_string(edge_pixels) + " work pixels): hair outside it is missing from the mask");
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
  CheckArgument(reference_iod_m > 0, "mask reference_iod_m must be > 0");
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
  CheckArgument(crown_half_width > 0 && crown_half_width <= 2,
                "mask crown_half_width must be in (0, 2]");
  CheckArgument(long_hair_delta_e >= 0, "mask long_hair_delta_e must be ≥ 0");
  CheckArgument(long_hair_below_chin >= 0 && long_hair_across >= 0,
                "mask long_hair_below_chin, long_hair_across must be ≥ 0");
  CheckArgument(cap_distance > 0 && lock_band > 0 && lock_above_brows >= 0 && lock_across >= 0 &&
                    lock_skin_distance >= 0,
                "mask headwear options: cap_distance, lock_band > 0; lock_above_brows, "
                "lock_across, lock_skin_distance ≥ 0");
  CheckArgument(outside_band_m >= 0 && outside_min_fraction > 0 && outside_min_fraction <= 1,
                "mask outside_band_m must be ≥ 0 and outside_min_fraction in (0, 1]");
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
  // Metres of the options' face per work pixel (FaceScale).
  const double mpp = ModelBox::Size().x() / w / FaceScale(options, aligned_landmarks, s);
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
  const auto [eye_a, eye_b] = EyeCentres(l);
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
  ContinueHairOutsidePhoto(options, aligned_landmarks, bust_depth, coverage, &mask);
  if (seeds) {
    cv::Mat big_labels;
    cv::resize(labels, big_labels, cv::Size(s, s), 0, 0, cv::INTER_NEAREST);
    seeds->size = s;
    seeds->labels.assign(big_labels.data, big_labels.data + n);
  }
  return mask;
}

}  // namespace hairgan
