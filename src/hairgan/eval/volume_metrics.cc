#include "hairgan/eval/volume_metrics.h"

#include <algorithm>
#include <cmath>

#include "hairgan/core/errors.h"

namespace hairgan {

VolumeMetrics CompareVolumes(const Volume& p, const Volume& t) {
  CheckArgument(p.channels == 3 && t.channels == 3, "volume metrics need 3-channel volumes");
  CheckArgument(p.depth == t.depth && p.height == t.height && p.width == t.width,
                "volume metrics: shapes differ (" + std::to_string(p.depth) + "x" +
                    std::to_string(p.height) + "x" + std::to_string(p.width) + " vs " +
                    std::to_string(t.depth) + "x" + std::to_string(t.height) + "x" +
                    std::to_string(t.width) + ")");
  const int64_t n = p.VoxelCount();
  VolumeMetrics m;
  double directed = 0, undirected = 0;
  for (int64_t i = 0; i < n; ++i) {
    const Eigen::Vector3f a(p.data[i], p.data[i + n], p.data[i + 2 * n]);
    const Eigen::Vector3f b(t.data[i], t.data[i + n], t.data[i + 2 * n]);
    const bool in_p = a.squaredNorm() > 0.25f, in_t = b.squaredNorm() > 0.25f;
    m.predicted_voxels += in_p;
    m.true_voxels += in_t;
    if (in_p && in_t) {
      ++m.both_voxels;
      const double c = std::clamp<double>(a.normalized().dot(b.normalized()), -1.0, 1.0);
      directed += std::acos(c);
      undirected += std::acos(std::fabs(c));
    }
  }
  const int64_t uni = m.predicted_voxels + m.true_voxels - m.both_voxels;
  m.iou = uni == 0 ? 1.0 : double(m.both_voxels) / uni;
  m.precision = m.predicted_voxels == 0 ? 1.0 : double(m.both_voxels) / m.predicted_voxels;
  m.recall = m.true_voxels == 0 ? 1.0 : double(m.both_voxels) / m.true_voxels;
  if (m.both_voxels > 0) {
    m.directed_angle_deg = directed / m.both_voxels * 180.0 / M_PI;
    m.undirected_angle_deg = undirected / m.both_voxels * 180.0 / M_PI;
  }
  return m;
}

VolumeMetrics AverageMetrics(const std::vector<VolumeMetrics>& all) {
  VolumeMetrics m;
  if (all.empty()) return m;
  for (const VolumeMetrics& x : all) {
    m.iou += x.iou;
    m.precision += x.precision;
    m.recall += x.recall;
    m.directed_angle_deg += x.directed_angle_deg;
    m.undirected_angle_deg += x.undirected_angle_deg;
    m.predicted_voxels += x.predicted_voxels;
    m.true_voxels += x.true_voxels;
    m.both_voxels += x.both_voxels;
  }
  const double k = 1.0 / all.size();
  m.iou *= k;
  m.precision *= k;
  m.recall *= k;
  m.directed_angle_deg *= k;
  m.undirected_angle_deg *= k;
  return m;
}

}  // namespace hairgan
