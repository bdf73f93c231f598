#include "hairgan/core/pose.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/resample_volume.h"
#include "hairgan/core/threads.h"

namespace hairgan {

namespace {
constexpr double kDegree = M_PI / 180.0;
}

void PoseOptions::Check() const {
  auto check_angle = [](double v, const char* name) {
    CheckArgument(std::isfinite(v) && v >= 0 && v <= 180, std::string("PoseOptions.") + name +
                                                              " must be in [0, 180] degrees, got " +
                                                              std::to_string(v));
  };
  check_angle(max_angle_x_deg, "max_angle_x_deg");
  check_angle(max_angle_y_deg, "max_angle_y_deg");
  check_angle(max_angle_z_deg, "max_angle_z_deg");
  CheckArgument(mirror_probability >= 0 && mirror_probability <= 1,
                "PoseOptions.mirror_probability must be in [0, 1], got " +
                    std::to_string(mirror_probability));
}

Eigen::Matrix3d Pose::RotationMatrix() const {
  return (Eigen::AngleAxisd(angle_z_deg * kDegree, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angle_y_deg * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angle_x_deg * kDegree, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d Pose::Linear() const {
  Eigen::Matrix3d m = RotationMatrix();
  if (mirror) m.col(0) *= -1.0;  // R · diag(−1, 1, 1)
  return m;
}

Eigen::Isometry3d Pose::Rotation() const {
  const Eigen::Vector3d c = ModelBox::Center();
  const Eigen::Matrix3d r = RotationMatrix();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = c - r * c;
  return t;
}

Eigen::Isometry3d Pose::Transform() const {
  const Eigen::Vector3d c = ModelBox::Center();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Linear();
  t.translation() = c - RotationMatrix() * c;
  return t;
}

Pose RandomPose(Rng& rng, const PoseOptions& options) {
  options.Check();
  Pose pose;
  pose.angle_x_deg = rng.Uniform(-options.max_angle_x_deg, options.max_angle_x_deg);
  pose.angle_y_deg = rng.Uniform(-options.max_angle_y_deg, options.max_angle_y_deg);
  pose.angle_z_deg = rng.Uniform(-options.max_angle_z_deg, options.max_angle_z_deg);
  pose.mirror = rng.Uniform() < options.mirror_probability;
  return pose;
}

HairModel ApplyPose(const Pose& pose, const HairModel& hair) {
  const Eigen::Matrix3f linear = pose.Linear().cast<float>();
  const Eigen::Vector3f offset = pose.Transform().translation().cast<float>();
  HairModel out = hair;
  ParallelFor(0, static_cast<int64_t>(out.strands.size()), [&](int64_t s) {
    for (Eigen::Vector3f& p : out.strands[s]) p = linear * p + offset;
  });
  return out;
}

Volume ApplyPose(const Pose& pose, const Volume& volume) {
  CheckArgument(volume.channels == 3,
                "ApplyPose: volume must have 3 channels, got " + std::to_string(volume.channels));
  const Eigen::Isometry3d inverse = pose.Transform().inverse();
  const Eigen::Matrix3d linear = pose.Linear();
  return ResampleVolume(volume, ResampleRule::kUnitOccupancy, [&](const Eigen::Vector3d& p) {
    return ResampleSource{inverse * p, linear};
  });
}

}  // namespace hairgan
