#include "hairgan/core/pose.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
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
  const VoxelGrid grid(volume.depth, volume.height, volume.width);
  const int D = volume.depth, H = volume.height, W = volume.width;
  const Eigen::Isometry3d inverse = pose.Transform().inverse();
  const Eigen::Matrix3f linear = pose.Linear().cast<float>();
  Volume out(3, D, H, W);
  const size_t n = static_cast<size_t>(volume.VoxelCount());
  ParallelFor(0, D, [&](int64_t d) {
    for (int h = 0; h < H; ++h) {
      for (int w = 0; w < W; ++w) {
        // Continuous voxel coordinates of the source point, shifted so that centres are integers.
        const Eigen::Vector3d c =
            grid.PointToVoxel(inverse * grid.VoxelCenter(static_cast<int>(d), h, w)) -
            Eigen::Vector3d::Constant(0.5);
        const int w0 = static_cast<int>(std::floor(c.x())),
                  h0 = static_cast<int>(std::floor(c.y())),
                  d0 = static_cast<int>(std::floor(c.z()));
        const float fw = static_cast<float>(c.x() - w0), fh = static_cast<float>(c.y() - h0),
                    fd = static_cast<float>(c.z() - d0);
        float occupancy = 0, best_weight = 0;
        Eigen::Vector3f sum = Eigen::Vector3f::Zero(), best = Eigen::Vector3f::Zero();
        for (int k = 0; k < 8; ++k) {
          const int sw = w0 + (k & 1), sh = h0 + ((k >> 1) & 1), sd = d0 + ((k >> 2) & 1);
          if (sw < 0 || sh < 0 || sd < 0 || sw >= W || sh >= H || sd >= D) continue;
          if (!volume.Occupied(sd, sh, sw)) continue;
          const float weight = ((k & 1) ? fw : 1 - fw) * (((k >> 1) & 1) ? fh : 1 - fh) *
                               (((k >> 2) & 1) ? fd : 1 - fd);
          const Eigen::Vector3f v = volume.Vector(sd, sh, sw);
          occupancy += weight;
          sum += weight * v;
          if (weight > best_weight) {
            best_weight = weight;
            best = v;
          }
        }
        if (occupancy < 0.5f) continue;
        const float norm = sum.norm();
        Eigen::Vector3f dir = norm > 0.1f * occupancy ? Eigen::Vector3f(sum / norm) : best;
        dir = linear * dir;
        dir.normalize();
        const size_t i = (static_cast<size_t>(d) * H + h) * W + w;
        out.data[i] = dir.x();
        out.data[n + i] = dir.y();
        out.data[2 * n + i] = dir.z();
      }
    }
  });
  return out;
}

}  // namespace hairgan
