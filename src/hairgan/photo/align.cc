#include "hairgan/photo/align.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/photo/face.h"

namespace hairgan {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

std::vector<double> LandmarkWeights(const AlignOptions& o) {
  namespace lm = landmarks68;
  std::vector<double> w(lm::kCount, 0.0);
  auto set = [&](int b, int e, double v) { std::fill(w.begin() + b, w.begin() + e, v); };
  set(lm::kJawBegin, lm::kJawEnd, o.jaw_weight);
  set(lm::kBrowBegin, lm::kBrowEnd, o.brow_weight);
  set(lm::kNoseBegin, lm::kNoseEnd, o.nose_weight);
  set(lm::kEyeBegin, lm::kEyeEnd, o.eye_weight);
  set(lm::kMouthBegin, lm::kMouthEnd, o.mouth_weight);
  return w;
}

// Projection of the rotated bust landmarks at angles a (degrees).
std::vector<Vector2d> Project(const std::vector<Vector3d>& points, const Vector3d& a,
                              const ImageCamera& camera) {
  Pose pose;
  pose.angle_x_deg = a.x();
  pose.angle_y_deg = a.y();
  pose.angle_z_deg = a.z();
  const Eigen::Isometry3d t = pose.Rotation();
  std::vector<Vector2d> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = camera.PointToPixel(t * points[i]);
  return out;
}

// Weighted least-squares s, t with s·q + t ≈ p.
void FitScaleTranslation(const std::vector<Vector2d>& q, const std::vector<Vector2d>& p,
                         const std::vector<double>& w, double* s, Vector2d* t) {
  double sw = 0;
  Vector2d qm = Vector2d::Zero(), pm = Vector2d::Zero();
  for (size_t i = 0; i < q.size(); ++i) {
    sw += w[i];
    qm += w[i] * q[i];
    pm += w[i] * p[i];
  }
  qm /= sw;
  pm /= sw;
  double num = 0, den = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    num += w[i] * (q[i] - qm).dot(p[i] - pm);
    den += w[i] * (q[i] - qm).squaredNorm();
  }
  *s = num / den;
  *t = pm - *s * qm;
}

}  // namespace

void AlignOptions::Check() const {
  for (double w : {eye_weight, nose_weight, mouth_weight, jaw_weight, brow_weight})
    CheckArgument(w >= 0 && std::isfinite(w), "align landmark weights must be finite and ≥ 0");
  CheckArgument(eye_weight + nose_weight + mouth_weight + jaw_weight + brow_weight > 0,
                "align landmark weights must not all be 0");
  CheckArgument(huber_m > 0, "align huber_m must be > 0, got " + std::to_string(huber_m));
  CheckArgument(pitch_prior_deg >= 0, "align pitch_prior_deg must be ≥ 0");
  CheckArgument(iterations >= 1 && iterations <= 200,
                "align iterations must be in [1, 200], got " + std::to_string(iterations));
}

Alignment Alignment::Resized(int new_size) const {
  Alignment out = *this;
  const double k = static_cast<double>(new_size) / size;
  out.size = new_size;
  out.scale *= k;
  out.translation *= k;
  out.landmark_rms_px *= k;
  return out;
}

std::vector<Vector2d> ProjectBustLandmarks(const Bust& bust, const Pose& pose, int size) {
  const ImageCamera camera(size);
  const Eigen::Isometry3d t = pose.Rotation();
  std::vector<Vector2d> out;
  for (const Vector3d& l : bust.Landmarks()) out.push_back(camera.PointToPixel(t * l));
  return out;
}

Alignment AlignToBust(const AlignOptions& options, const std::vector<Vector2d>& landmarks,
                      const Bust& bust, int size) {
  options.Check();
  CheckArgument(landmarks.size() == landmarks68::kCount,
                "AlignToBust needs 68 landmarks, got " + std::to_string(landmarks.size()));
  CheckArgument(size >= 16, "AlignToBust: image size must be ≥ 16, got " + std::to_string(size));
  const ImageCamera camera(size);
  const std::vector<Vector3d> points = bust.Landmarks();
  const std::vector<double> group = LandmarkWeights(options);
  const double huber = options.huber_m / camera.pixel_size();
  const int n = landmarks68::kCount;

  double s;
  Vector2d t;
  Vector3d a = Vector3d::Zero();
  std::vector<double> w = group;
  FitScaleTranslation(landmarks, Project(points, a, camera), w, &s, &t);

  auto residuals = [&](double s_, const Vector2d& t_, const Vector3d& a_) {
    const std::vector<Vector2d> p = Project(points, a_, camera);
    std::vector<Vector2d> r(n);
    for (int i = 0; i < n; ++i) r[i] = s_ * landmarks[i] + t_ - p[i];
    return r;
  };
  // Pitch prior: prior·(angle_x / σ)² with prior = Σ group weights · huber², so a pitch of σ
  // costs as much as every used landmark off by the Huber threshold.
  double group_sum = 0;
  for (double g : group) group_sum += g;
  const double prior =
      options.pitch_prior_deg > 0
          ? group_sum * huber * huber / (options.pitch_prior_deg * options.pitch_prior_deg)
          : 0.0;
  auto cost = [&](const std::vector<Vector2d>& r, const Vector3d& a_) {
    double c = prior * a_.x() * a_.x();
    for (int i = 0; i < n; ++i) c += w[i] * r[i].squaredNorm();
    return c;
  };
  auto reweight = [&](const std::vector<Vector2d>& r) {
    for (int i = 0; i < n; ++i) {
      const double e = r[i].norm();
      w[i] = group[i] * (e <= huber ? 1.0 : huber / e);
    }
  };

  const int dof = options.fit_rotation ? 6 : 3;
  double lambda = 1e-3;
  std::vector<Vector2d> r = residuals(s, t, a);
  for (int it = 0; it < options.iterations; ++it) {
    reweight(r);
    const double c0 = cost(r, a);
    // Jacobian of the 2n residuals w.r.t. (s, tx, ty, ax, ay, az); angles numerically.
    Eigen::MatrixXd j(2 * n, dof);
    Eigen::VectorXd e(2 * n), sw(2 * n);
    for (int i = 0; i < n; ++i) {
      j.row(2 * i).head(3) << landmarks[i].x(), 1, 0;
      j.row(2 * i + 1).head(3) << landmarks[i].y(), 0, 1;
      e.segment<2>(2 * i) = r[i];
      sw(2 * i) = sw(2 * i + 1) = w[i];
    }
    if (options.fit_rotation) {
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-4;
        Vector3d ap = a, am = a;
        ap(k) += h;
        am(k) -= h;
        const std::vector<Vector2d> pp = Project(points, ap, camera),
                                    pm = Project(points, am, camera);
        for (int i = 0; i < n; ++i) j.block<2, 1>(2 * i, 3 + k) = -(pp[i] - pm[i]) / (2 * h);
      }
    }
    const Eigen::MatrixXd jtw = j.transpose() * sw.asDiagonal();
    Eigen::MatrixXd jtj = jtw * j;
    Eigen::VectorXd g = jtw * e;
    if (options.fit_rotation && prior > 0) {
      jtj(3, 3) += prior;
      g(3) += prior * a.x();
    }
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-9);
      const Eigen::VectorXd step = -damped.ldlt().solve(g);
      const double s1 = s + step(0);
      const Vector2d t1 = t + step.segment<2>(1);
      const Vector3d a1 = options.fit_rotation ? Vector3d(a + step.tail<3>()) : a;
      const std::vector<Vector2d> r1 = residuals(s1, t1, a1);
      if (cost(r1, a1) < c0) {
        improved = true;
        s = s1;
        t = t1;
        a = a1;
        r = r1;
        lambda = std::max(lambda * 0.3, 1e-9);
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }

  Alignment out;
  out.size = size;
  if (options.clamp_to_training_range) {
    const PoseOptions ranges;
    const Vector3d limit(ranges.max_angle_x_deg, ranges.max_angle_y_deg, ranges.max_angle_z_deg);
    const Vector3d clamped = a.cwiseMax(-limit).cwiseMin(limit);
    if (clamped != a) {
      out.clamped = true;
      a = clamped;
      FitScaleTranslation(landmarks, Project(points, a, camera), w, &s, &t);
      r = residuals(s, t, a);
    }
  }
  out.scale = s;
  out.translation = t;
  out.pose.angle_x_deg = a.x();
  out.pose.angle_y_deg = a.y();
  out.pose.angle_z_deg = a.z();
  out.rotation = out.pose.RotationMatrix();
  out.bust_pose = out.pose.Rotation();
  double sum = 0;
  int used = 0;
  for (int i = 0; i < n; ++i) {
    if (group[i] <= 0) continue;
    sum += r[i].squaredNorm();
    ++used;
  }
  out.landmark_rms_px = std::sqrt(sum / std::max(1, used));
  out.landmark_rms_m = out.landmark_rms_px * camera.pixel_size();
  return out;
}

namespace {

// The 2 × 3 matrix of cv::warpAffine (destination → source is its inverse) mapping photo pixels
// (OpenCV integer-centred) to model pixels at `size` for a photo shrunk beforehand by `pre`.
cv::Mat AffineForWarp(const Alignment& alignment, int size, double pre) {
  const Alignment a = alignment.Resized(size);
  // m_cont = s·q_cont + t with q_cont = (q_int + 0.5)/pre and m_int = m_cont − 0.5.
  const double s = a.scale / pre;
  cv::Mat m = (cv::Mat_<double>(2, 3) << s, 0, a.translation.x() + 0.5 * s - 0.5, 0, s,
               a.translation.y() + 0.5 * s - 0.5);
  return m;
}

}  // namespace

Image WarpToModelSpace(const Image& photo, const Alignment& alignment, int size,
                       std::vector<uint8_t>* coverage) {
  CheckArgument(photo.width > 0 && photo.height > 0 && photo.channels >= 1 && photo.channels <= 4,
                "WarpToModelSpace: empty photo");
  CheckArgument(size >= 1 && alignment.size >= 1 && alignment.scale > 0,
                "WarpToModelSpace: invalid size or alignment");
  const double s = alignment.Resized(size).scale;
  cv::Mat src(photo.height, photo.width, CV_32FC(photo.channels),
              const_cast<float*>(photo.pixels.data()));
  double pre = 1.0;
  cv::Mat shrunk = src;
  if (s < 0.75) {
    // Area pre-filter to about the target resolution, then a mild bilinear warp.
    pre = s;
    const int w = std::max(1, static_cast<int>(std::lround(photo.width * pre)));
    const int h = std::max(1, static_cast<int>(std::lround(photo.height * pre)));
    cv::resize(src, shrunk, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    pre = 0.5 * (static_cast<double>(w) / photo.width + static_cast<double>(h) / photo.height);
  }
  cv::Mat dst;
  cv::warpAffine(shrunk, dst, AffineForWarp(alignment, size, pre), cv::Size(size, size),
                 cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  Image out(size, size, photo.channels);
  for (int v = 0; v < size; ++v)
    std::copy_n(dst.ptr<float>(v), size * photo.channels,
                &out.pixels[static_cast<size_t>(v) * size * photo.channels]);
  if (coverage) {
    coverage->assign(static_cast<size_t>(size) * size, 0);
    const Alignment a = alignment.Resized(size);
    for (int v = 0; v < size; ++v)
      for (int u = 0; u < size; ++u) {
        const Eigen::Vector2d q = a.ModelToPhoto({u + 0.5, v + 0.5});
        (*coverage)[static_cast<size_t>(v) * size + u] =
            q.x() >= 0 && q.y() >= 0 && q.x() <= photo.width && q.y() <= photo.height;
      }
  }
  return out;
}

std::vector<uint8_t> WarpMaskToModelSpace(const std::vector<uint8_t>& mask, int width, int height,
                                          const Alignment& alignment, int size) {
  CheckArgument(mask.size() == static_cast<size_t>(width) * height,
                "WarpMaskToModelSpace: mask size does not match width·height");
  Image m(width, height, 1);
  for (size_t i = 0; i < mask.size(); ++i) m.pixels[i] = mask[i] ? 1.0f : 0.0f;
  const Image warped = WarpToModelSpace(m, alignment, size);
  std::vector<uint8_t> out(warped.pixels.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = warped.pixels[i] >= 0.5f;
  return out;
}

}  // namespace hairgan
