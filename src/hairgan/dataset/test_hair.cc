#include "hairgan/dataset/test_hair.h"

#include <algorithm>
#include <cmath>

#include "hairgan/core/random.h"

namespace hairgan::testing {

Strand StraightStrand(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int points) {
  Strand s;
  for (int i = 0; i < points; ++i) {
    const double t = points == 1 ? 0.0 : double(i) / (points - 1);
    s.push_back((a + t * (b - a)).cast<float>());
  }
  return s;
}

HairModel ShellHairstyle(const Eigen::Vector3d& centre, double r_inner, double r_outer,
                         double polar_end, int strands, int points, uint64_t seed) {
  Rng rng(seed);
  HairModel hair;
  for (int k = 0; k < strands; ++k) {
    const double azimuth = 2 * M_PI * (k + rng.Uniform()) / strands;
    const double radius = rng.Uniform(r_inner, r_outer);
    const double polar0 = rng.Uniform(0.05, 0.3);
    Strand s;
    for (int i = 0; i < points; ++i) {
      const double polar = polar0 + (polar_end - polar0) * i / (points - 1);
      s.push_back(
          (centre + radius * Eigen::Vector3d(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                             std::sin(polar) * std::cos(azimuth)))
              .cast<float>());
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

HairModel SyntheticHairstyle(const SyntheticHead& head, int strands, int points, uint64_t seed) {
  Rng rng(seed);
  HairModel hair;
  const Eigen::Vector3d down(0, -1, 0);
  while (static_cast<int>(hair.strands.size()) < strands) {
    const Eigen::Vector3d n = rng.UnitVector();
    const double elevation = std::asin(std::clamp(n.y(), -1.0, 1.0));
    const double azimuth = std::atan2(n.x(), n.z());            // 0 = face direction (+z)
    if (elevation < -0.15) continue;                            // scalp: upper part only
    if (std::abs(azimuth) < 1.0 && elevation < 0.55) continue;  // not on the face
    const double length = rng.Uniform(0.10, 0.35);
    const double step = length / (points - 1);
    const double wave_amp = rng.Uniform(0.0, 0.012), wave_len = rng.Uniform(0.03, 0.08);
    const double phase = rng.Uniform(0, 2 * M_PI);
    const double lift = rng.Uniform(0.002, 0.03);  // how far the strand stands off the head
    Eigen::Vector3d p = head.centre + head.radius * n;
    Eigen::Vector3d dir = n;
    Eigen::Vector3d side = n.cross(Eigen::Vector3d::UnitY());
    if (side.norm() < 1e-3) side = Eigen::Vector3d::UnitX();
    side.normalize();
    Strand s;
    s.push_back(p.cast<float>());
    double travelled = 0;
    for (int i = 1; i < points; ++i) {
      // Bend towards "down" faster once away from the root; wave sideways.
      const double pull = std::min(1.0, 6.0 * step * (1.0 + 20 * travelled));
      dir = (dir + pull * down).normalized();
      travelled += step;
      Eigen::Vector3d q = p + step * dir;
      const double wave = wave_amp * std::sin(2 * M_PI * travelled / wave_len + phase);
      q += side * (wave - wave_amp * std::sin(2 * M_PI * (travelled - step) / wave_len + phase));
      // Stay outside the head by `lift` (grows from 0 at the root).
      const Eigen::Vector3d r = q - head.centre;
      const double min_r = head.radius + std::min(lift, travelled * 0.5);
      if (r.norm() < min_r) q = head.centre + r.normalized() * min_r;
      dir = (q - p).normalized();
      p = q;
      s.push_back(p.cast<float>());
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

VoxelMask SphereMask(const VoxelGrid& grid, const Eigen::Vector3d& centre, double radius) {
  VoxelMask mask(grid.depth(), grid.height(), grid.width());
  for (int d = 0; d < grid.depth(); ++d) {
    for (int h = 0; h < grid.height(); ++h) {
      for (int w = 0; w < grid.width(); ++w) {
        mask.at(d, h, w) = (grid.VoxelCenter(d, h, w) - centre).norm() < radius;
      }
    }
  }
  return mask;
}

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = b - a;
  const double t = std::clamp((p - a).dot(u) / u.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * u)).norm();
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = a.normalized().dot(b.normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

double OccupancyIoU(const Volume& a, const Volume& b) {
  int64_t both = 0, either = 0;
  for (int d = 0; d < a.depth; ++d) {
    for (int h = 0; h < a.height; ++h) {
      for (int w = 0; w < a.width; ++w) {
        const bool x = a.Occupied(d, h, w), y = b.Occupied(d, h, w);
        both += x && y;
        either += x || y;
      }
    }
  }
  return either == 0 ? 1.0 : double(both) / either;
}

}  // namespace hairgan::testing
