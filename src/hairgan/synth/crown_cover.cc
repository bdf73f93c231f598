#include "hairgan/synth/crown_cover.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"
#include "hairgan/synth/front_view.h"

namespace hairgan {
namespace {

// A probe is hidden when the bust's front surface at its pixel lies this far in front of it (m).
constexpr double kSeenDepthTolerance = 0.005;
// The photo's direction, projected onto the tangent plane, must keep this much of its length.
constexpr double kMinSeenTangent = 0.3;

}  // namespace

void CrownCoverOptions::Check() const {
  CheckArgument(probe_count == 0 || (probe_count >= 100 && probe_count <= 1000000),
                "crown cover: probe_count must be 0 or in [100, 1e6]");
  CheckArgument(radius > 0 && radius <= 0.3, "crown cover: radius must be in (0, 0.3] m");
  CheckArgument(max_gap_degrees > 0 && max_gap_degrees < 180,
                "crown cover: max_gap_degrees must be in (0, 180)");
  CheckArgument(layer_voxels >= 0.5 && layer_voxels <= 4,
                "crown cover: layer_voxels must be in [0.5, 4]");
  CheckArgument(min_weak_norm >= 0 && min_weak_norm <= 0.5,
                "crown cover: min_weak_norm must be in [0, 0.5]");
  CheckArgument(back_normal_z >= -1 && back_normal_z <= 1,
                "crown cover: back_normal_z must be in [-1, 1]");
  CheckArgument(back_min_top_cover > 0 && back_min_top_cover <= 1,
                "crown cover: back_min_top_cover must be in (0, 1]");
  CheckArgument(seen_normal_z >= -1 && seen_normal_z <= 1,
                "crown cover: seen_normal_z must be in [-1, 1]");
}

Volume CoverCrown(const CrownCoverOptions& options, const Volume& volume, const Bust& bust,
                  CrownCoverStats* stats, const Maps* maps, std::vector<uint8_t>* added) {
  options.Check();
  CrownCoverStats local;
  CrownCoverStats& st = stats ? *stats : local;
  st = CrownCoverStats{};
  Volume out = volume;
  if (added) added->assign(static_cast<size_t>(volume.VoxelCount()), 0);
  if (!options.enabled) return out;
  const VoxelGrid grid(volume.depth, volume.height, volume.width);
  const double voxel = grid.step();
  const int probe_count =
      options.probe_count > 0
          ? options.probe_count
          : std::max(4000,
                     static_cast<int>(std::min(1e6, bust.ScalpArea() / std::pow(voxel / 2, 2))));
  const std::vector<ScalpPoint> probes = bust.SampleScalp(probe_count, options.seed);
  st.probes = static_cast<int64_t>(probes.size());

  auto occupied_at = [&](const Eigen::Vector3d& p) {
    int d, h, w;
    return grid.PointToIndex(p, &d, &h, &w) && volume.Occupied(d, h, w);
  };
  std::vector<uint8_t> covered(probes.size(), 0);
  ParallelFor(0, static_cast<int64_t>(probes.size()), [&](int64_t i) {
    for (double t : {0.5, 1.0, 1.5, 2.0, 2.5})
      if (occupied_at(probes[i].position + t * voxel * probes[i].normal)) {
        covered[i] = 1;
        return;
      }
  });
  std::vector<int> covered_index;
  for (size_t i = 0; i < probes.size(); ++i)
    if (covered[i]) covered_index.push_back(static_cast<int>(i));
  st.covered = static_cast<int64_t>(covered_index.size());
  if (covered_index.empty()) return out;

  // 2. Enclosed probes: the largest angular gap of the covered neighbours in the tangent plane.
  const double radius2 = options.radius * options.radius;
  const double max_gap = options.max_gap_degrees * M_PI / 180;
  // Why an uncovered probe gets the layer of step 3 (kNone: it does not).
  enum Layer : uint8_t { kNone, kEnclosed, kHiddenBack, kSeen };
  std::vector<Layer> layer(probes.size(), kNone);
  ParallelFor(0, static_cast<int64_t>(probes.size()), [&](int64_t i) {
    if (covered[i]) return;
    const Eigen::Vector3d& p = probes[i].position;
    const Eigen::Vector3d n = probes[i].normal;
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::vector<double> angles;
    for (int j : covered_index) {
      const Eigen::Vector3d q = probes[j].position - p;
      if (q.squaredNorm() > radius2) continue;
      angles.push_back(std::atan2(q.dot(e2), q.dot(e1)));
    }
    if (angles.size() < 3) return;
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2 * M_PI - angles.back();
    for (size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
    layer[i] = gap < max_gap ? kEnclosed : kNone;
  });

  // 2b. The hidden back, when the top is covered.
  constexpr double kTopNormalY = 0.7;
  for (size_t i = 0; i < probes.size(); ++i)
    if (probes[i].normal.y() >= kTopNormalY) {
      ++st.top;
      st.top_covered += covered[i];
    }
  if (options.cover_back && st.top > 0 &&
      st.top_covered >= options.back_min_top_cover * static_cast<double>(st.top))
    for (size_t i = 0; i < probes.size(); ++i)
      if (!covered[i] && layer[i] == kNone && probes[i].normal.z() < options.back_normal_z) {
        layer[i] = kHiddenBack;
        ++st.back;
      }

  // 2c. The scalp the photo shows under its hair mask, with the photo's direction.
  std::vector<Eigen::Vector3f> seen_direction(probes.size(), Eigen::Vector3f::Zero());
  if (options.cover_seen && maps) {
    synth_internal::CheckFrontViewMaps(*maps, "crown cover");
    const int s = maps->width;
    const ImageCamera camera(s);
    for (size_t i = 0; i < probes.size(); ++i) {
      const ScalpPoint& r = probes[i];
      if (covered[i] || layer[i] != kNone || r.normal.z() <= options.seen_normal_z) continue;
      int u, v;
      if (!synth_internal::PixelOf(camera, s, r.position, &u, &v) ||
          !synth_internal::MaskAt(*maps, u, v) ||
          synth_internal::HiddenByBust(*maps, u, v, r.position.z(), kSeenDepthTolerance))
        continue;
      // The 5 × 5 pixels around it, every hair pixel weighing at least 0.05.
      Eigen::Vector2d d2;
      if (!synth_internal::MeanMapDirection(*maps, u - 2, v - 2, u + 3, v + 3, 0, 0.05, &d2))
        continue;
      if (synth_internal::MapDirectionAt(*maps, u, v).dot(d2) < 0) d2 = -d2;
      const Eigen::Vector3d d3(d2.x(), d2.y(), 0);
      const Eigen::Vector3d tangent = d3 - d3.dot(r.normal) * r.normal;
      if (tangent.norm() < kMinSeenTangent) continue;  // the photo's hair runs along the normal
      seen_direction[i] = tangent.normalized().cast<float>();
      layer[i] = kSeen;
      ++st.seen;
    }
  }

  // 3. A layer of unit vectors over the enclosed, hidden back and seen probes.
  const Eigen::Vector3d down(0, -1, 0);
  for (size_t i = 0; i < probes.size(); ++i) {
    if (layer[i] == kNone) continue;
    st.enclosed += layer[i] == kEnclosed;
    const ScalpPoint& r = probes[i];
    for (double t = 0.5; t <= options.layer_voxels + 1e-9; t += 0.5) {
      int d, h, w;
      if (!grid.PointToIndex(r.position + t * voxel * r.normal, &d, &h, &w)) continue;
      if (out.Occupied(d, h, w) || bust.SignedDistance(grid.VoxelCenter(d, h, w)) < 0) continue;
      Eigen::Vector3f v = layer[i] == kSeen ? seen_direction[i] : volume.Vector(d, h, w);
      if (v.norm() < options.min_weak_norm) {
        // Sign-aligned mean of the occupied neighbours.
        Eigen::Vector3f sum = Eigen::Vector3f::Zero(), ref = Eigen::Vector3f::Zero();
        for (int dd = -1; dd <= 1; ++dd)
          for (int hh = -1; hh <= 1; ++hh)
            for (int ww = -1; ww <= 1; ++ww) {
              const int a = d + dd, b = h + hh, c = w + ww;
              if (a < 0 || b < 0 || c < 0 || a >= volume.depth || b >= volume.height ||
                  c >= volume.width || !volume.Occupied(a, b, c))
                continue;
              const Eigen::Vector3f u = volume.Vector(a, b, c).normalized();
              if (ref.squaredNorm() == 0) ref = u;
              sum += u.dot(ref) < 0 ? -u : u;
            }
        v = sum;
      }
      if (v.norm() < 1e-6) {
        // The scalp tangent pointing down the head (backwards at the very top).
        Eigen::Vector3d tangent = down - down.dot(r.normal) * r.normal;
        if (tangent.norm() < 0.2) {
          const Eigen::Vector3d back(0, 0, -1);
          tangent = back - back.dot(r.normal) * r.normal;
        }
        v = tangent.normalized().cast<float>();
      }
      v.normalize();
      for (int c = 0; c < 3; ++c) out.at(c, d, h, w) = v[c];
      if (added) (*added)[(static_cast<size_t>(d) * volume.height + h) * volume.width + w] = 1;
      ++st.voxels_added;
    }
  }
  return out;
}

}  // namespace hairgan
