// Synthetic strand sets for the render tests and benchmark (not part of the library API).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "hairgan/core/random.h"
#include "hairgan/core/types.h"

namespace hairgan::render_testing {

// A straight strand of `points` points from `root` to `tip` (model space).
inline Strand StraightStrand(const Eigen::Vector3d& root, const Eigen::Vector3d& tip, int points) {
  Strand s(points);
  for (int i = 0; i < points; ++i) {
    const double f = static_cast<double>(i) / (points - 1);
    s[i] = (root + f * (tip - root)).cast<float>();
  }
  return s;
}

// A fan of `count` curved strands in front of the face: roots along an arc around the top of the
// head, each strand bending outwards and down like a parted fringe; z spread over ±3 cm.
inline HairModel StrandFan(int count, int points, uint64_t seed) {
  Rng rng(seed);
  HairModel hair;
  const Eigen::Vector3d center(0.0, 1.75, 0.10);
  for (int i = 0; i < count; ++i) {
    const double a = -1.3 + 2.6 * (i + 0.5) / count + rng.Uniform(-0.01, 0.01);
    const double length = rng.Uniform(0.20, 0.32);
    const double z = 0.10 + rng.Uniform(-0.03, 0.03);
    Strand s(points);
    Eigen::Vector3d p = center + 0.05 * Eigen::Vector3d(std::sin(a), std::cos(a), 0.0);
    p.z() = z;
    double heading = a;  // angle from +y, clockwise towards +x
    const double step = length / (points - 1);
    for (int k = 0; k < points; ++k) {
      s[k] = p.cast<float>();
      // Bend towards pointing down (heading → ±π), faster for strands nearer the parting.
      const double target = a >= 0 ? M_PI : -M_PI;
      heading += 0.05 * (target - heading) * (1.0 + 0.3 * std::sin(9.0 * k / points + i));
      p += step * Eigen::Vector3d(std::sin(heading), std::cos(heading), 0.0);
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

// A full, bob-like hairdo of `count` strands × `points` points: roots on the upper part of a head
// sphere (centre (0, 1.72, 0), radius 0.1 m), strands leaving along the normal, then falling under
// a "gravity" bend while staying outside the sphere, with a gentle wave. Lengths 0.15–0.35 m.
inline HairModel SyntheticHairdo(int count, int points, uint64_t seed) {
  Rng rng(seed);
  const Eigen::Vector3d center(0.0, 1.72, 0.0);
  const double radius = 0.1;
  HairModel hair;
  hair.strands.reserve(count);
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d n;
    do {
      n = rng.UnitVector();
    } while (n.y() < 0.05 || n.z() > 0.6 + 0.4 * n.y());  // top and back, not over the face
    const double length = rng.Uniform(0.15, 0.35);
    const double wave_phase = rng.Uniform(0, 2 * M_PI);
    const double wave = rng.Uniform(0.0, 0.6);
    Strand s(points);
    Eigen::Vector3d p = center + radius * n;
    Eigen::Vector3d d = n;
    const double step = length / (points - 1);
    for (int k = 0; k < points; ++k) {
      s[k] = p.cast<float>();
      // Gravity bend, and a wave about the tangent.
      d += 0.08 * Eigen::Vector3d(0, -1, 0);
      const Eigen::Vector3d side = d.cross(Eigen::Vector3d::UnitY());
      if (side.squaredNorm() > 1e-12) {
        d += 0.05 * wave * std::sin(wave_phase + 0.4 * k) * side.normalized();
      }
      d.normalize();
      p += step * d;
      // Stay outside the head sphere (slightly).
      const Eigen::Vector3d r = p - center;
      if (r.norm() < radius * 1.02) p = center + radius * 1.02 * r.normalized();
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

}  // namespace hairgan::render_testing
