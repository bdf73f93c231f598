#include "hairgan/synth/fill_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/synth/front_view.h"

namespace hairgan {

void FillOptions::Check() const {
  CheckArgument(cover_radius_px >= 0 && cover_radius_px <= 8,
                "fill: cover_radius_px must be in [0, 8]");
  CheckArgument(min_area_px >= 0, "fill: min_area_px must be >= 0");
  CheckArgument(step > 0, "fill: step must be > 0 m");
  CheckArgument(max_length > 0 && max_root_length > 0,
                "fill: max_length and max_root_length must be > 0 m");
  CheckArgument(layer >= 0 && layer_ramp >= 0, "fill: layer and layer_ramp must be >= 0 m");
  CheckArgument(strand_cover_px > 0 && strand_cover_px <= 8,
                "fill: strand_cover_px must be in (0, 8]");
  CheckArgument(max_strands >= 0, "fill: max_strands must be >= 0");
  CheckArgument(strands_per_seed >= 1 && strands_per_seed <= 16,
                "fill: strands_per_seed must be in [1, 16]");
  CheckArgument(smoothing_px >= 0 && smoothing_px <= 16, "fill: smoothing_px must be in [0, 16]");
}

namespace {

// Where the bust is not behind it, a strand may rise this far above its root (m), and
// above the bust's outline by the hair's thickness over the top of the head (m).
constexpr double kMaxRiseOffBust = 0.003;
constexpr double kMaxOverOutline = 0.012;

// Sets the pixels within `radius` of (u, v) (continuous pixel coordinates) in `image` (S × S).
void Disc(std::vector<uint8_t>* image, int s, const Eigen::Vector2d& q, double radius) {
  const int r = static_cast<int>(std::ceil(radius));
  const int cu = static_cast<int>(std::floor(q.x())), cv = static_cast<int>(std::floor(q.y()));
  for (int v = cv - r; v <= cv + r; ++v)
    for (int u = cu - r; u <= cu + r; ++u) {
      if (u < 0 || v < 0 || u >= s || v >= s) continue;
      const double du = u + 0.5 - q.x(), dv = v + 0.5 - q.y();
      if (du * du + dv * dv <= radius * radius + 0.25) (*image)[static_cast<size_t>(v) * s + u] = 1;
    }
}

// Drops the 4-connected components of `image` smaller than `min_area`.
void DropSmallComponents(std::vector<uint8_t>* image, int s, int min_area) {
  std::vector<int> label(image->size(), -1), stack, members;
  for (size_t start = 0; start < image->size(); ++start) {
    if (!(*image)[start] || label[start] >= 0) continue;
    members.clear();
    stack.assign(1, static_cast<int>(start));
    label[start] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int u = i % s, v = i / s;
      const int next[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= s || n[1] >= s) continue;
        const int j = n[1] * s + n[0];
        if ((*image)[j] && label[j] < 0) {
          label[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (static_cast<int>(members.size()) < min_area)
      for (int i : members) (*image)[i] = 0;
  }
}

}  // namespace

FillStats FillBareMask(const FillOptions& options, const Maps& maps, const Bust& bust,
                       HairModel* hair) {
  options.Check();
  synth_internal::CheckFrontViewMaps(maps, "fill");
  FillStats stats;
  if (!options.enabled) return stats;
  const int s = maps.width;
  const size_t n = static_cast<size_t>(s) * s;
  const ImageCamera camera(s);
  auto pixel_of = [&](const Eigen::Vector2d& xy, int* u, int* v) {
    return synth_internal::PixelOf(camera, s, {xy.x(), xy.y(), 0.0}, u, v);
  };
  auto in_mask = [&](int u, int v) { return synth_internal::MaskAt(maps, u, v); };

  // 1. The bare mask.
  std::vector<uint8_t> seen(n, 0), bare(n, 0), added(n, 0);
  for (const Strand& strand : hair->strands)
    for (const Eigen::Vector3f& p : strand) {
      int u, v;
      if (!synth_internal::PixelOf(camera, s, p.cast<double>(), &u, &v)) continue;
      if (synth_internal::HiddenByBust(maps, u, v, p.z(), 0.002)) continue;
      Disc(&seen, s, camera.PointToPixel(p.cast<double>()), options.cover_radius_px);
    }
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      bare[i] = in_mask(u, v) && !seen[i];
    }
  DropSmallComponents(&bare, s, options.min_area_px);
  for (uint8_t b : bare) stats.bare_pixels += b;
  if (stats.bare_pixels == 0) return stats;

  const Eigen::Vector3d centre3 = bust.HeadCenter();
  const Eigen::Vector2d centre(centre3.x(), centre3.y());
  // The image orientation smoothed over a (2·smoothing_px + 1)² box: the doubled-angle vectors
  // (cos 2θ, sin 2θ), weighted by the map's confidence, summed (a structure-tensor average, so
  // opposite signs do not cancel); the trace picks the sign.
  std::vector<Eigen::Vector2d> doubled(n, Eigen::Vector2d::Zero()), rows(n);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      if (!in_mask(u, v)) continue;
      const Eigen::Vector2d d(2.0 * maps.at(0, v, u) - 1, 2.0 * maps.at(1, v, u) - 1);
      const double a = std::atan2(d.y(), d.x()), c = std::max(0.05f, maps.at(2, v, u));
      doubled[static_cast<size_t>(v) * s + u] =
          c * Eigen::Vector2d(std::cos(2 * a), std::sin(2 * a));
    }
  const int r = options.smoothing_px;
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int k = std::max(0, u - r); k <= std::min(s - 1, u + r); ++k)
        sum += doubled[static_cast<size_t>(v) * s + k];
      rows[static_cast<size_t>(v) * s + u] = sum;
    }
  std::vector<Eigen::Vector2d> smoothed(n, Eigen::Vector2d::Zero());
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int k = std::max(0, v - r); k <= std::min(s - 1, v + r); ++k)
        sum += rows[static_cast<size_t>(k) * s + u];
      const double a = 0.5 * std::atan2(sum.y(), sum.x());
      smoothed[static_cast<size_t>(v) * s + u] = Eigen::Vector2d(std::cos(a), std::sin(a));
    }
  // The unit image direction at a point (model axes), sign-aligned with `along`; zero outside
  // the mask or the picture.
  auto direction = [&](const Eigen::Vector2d& xy, const Eigen::Vector2d& along) {
    int u, v;
    if (!pixel_of(xy, &u, &v) || !in_mask(u, v)) return Eigen::Vector2d(0, 0);
    const Eigen::Vector2d d = smoothed[static_cast<size_t>(v) * s + u];
    return d.dot(along) < 0 ? Eigen::Vector2d(-d) : d;
  };
  auto front_z = [&](const Eigen::Vector2d& xy, double* z) {
    int u, v;
    return pixel_of(xy, &u, &v) && synth_internal::BustFrontZ(maps, u, v, z);
  };
  // The top of the bust's outline in each pixel column (y, m; −∞ in a column without bust).
  std::vector<double> outline_top(s, -std::numeric_limits<double>::infinity());
  for (int u = 0; u < s; ++u)
    for (int v = 0; v < s; ++v) {
      double z;
      if (synth_internal::BustFrontZ(maps, u, v, &z)) {
        outline_top[u] = camera.PixelCenter(u, v).y();
        break;
      }
    }
  // Traces from `start` along the field, first step along `first`, until `stop` says so.
  auto trace = [&](const Eigen::Vector2d& start, const Eigen::Vector2d& first, double max_len,
                   const auto& stop) {
    std::vector<Eigen::Vector2d> points;
    Eigen::Vector2d p = start, along = first;
    for (double len = 0; len < max_len; len += options.step) {
      const Eigen::Vector2d d = direction(p, along);
      if (d.isZero()) break;
      p += options.step * d;
      along = d;
      points.push_back(p);
      if (stop(p)) return std::make_pair(points, true);
    }
    return std::make_pair(points, false);
  };

  for (int v = 0; v < s && stats.strands_added < options.max_strands; ++v)
    for (int u = 0; u < s && stats.strands_added < options.max_strands; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      if (!bare[i] || added[i]) continue;
      const Eigen::Vector2d seed = camera.PixelCenter(u, v);
      // Roots lie up the head, and towards its middle for hair that runs across.
      const Eigen::Vector2d rootward_hint =
          Eigen::Vector2d(0, 1) + 0.5 * Eigen::Vector2d(centre.x() - seed.x(), 0).normalized();
      const Eigen::Vector2d d0 = direction(seed, rootward_hint);
      if (d0.isZero()) continue;
      // 3. Rootwards, to a front point on the scalp.
      auto on_scalp = [&](const Eigen::Vector2d& xy) {
        double z;
        return front_z(xy, &z) && bust.OnScalp({xy.x(), xy.y(), z}, 0.002);
      };
      auto [rootward, rooted] = trace(seed, d0, options.max_root_length, on_scalp);
      if (!rooted) {
        ++stats.seeds_without_root;
        added[i] = 1;  // not seeded again
        continue;
      }
      // Tipwards, over the bare mask only (the volume's hair stays in front where it is).
      auto [tipward, unused] = trace(seed, -d0, options.max_length, [&](const Eigen::Vector2d& xy) {
        int pu, pv;
        return !pixel_of(xy, &pu, &pv) || !bare[static_cast<size_t>(pv) * s + pu];
      });
      (void)unused;
      std::vector<Eigen::Vector2d> path(rootward.rbegin(), rootward.rend());
      path.push_back(seed);
      path.insert(path.end(), tipward.begin(), tipward.end());
      // Off the bust's outline the front view gives no depth and a strand keeps the z of its last
      // point over the bust: hanging beside the face that is a lock, but rising over the head it
      // would stand up in that plane. So a path ends where it rises off the bust above its root
      // and farther over the outline than the hair's thickness, and a seed there gives no strand
      // (that hair is the volume's; the fit grows it out).
      auto over_the_head = [&](const Eigen::Vector2d& xy) {
        int pu, pv;
        double z;
        if (xy.y() <= path[0].y() + kMaxRiseOffBust || front_z(xy, &z)) return false;
        return !pixel_of(xy, &pu, &pv) || xy.y() > outline_top[pu] + kMaxOverOutline;
      };
      if (over_the_head(seed)) {
        added[i] = 1;
        continue;
      }
      path.erase(std::find_if(path.begin(), path.end(), over_the_head), path.end());
      if (path.size() < 2) continue;
      // 4. Lifted onto the bust's front surface plus the layer; strands_per_seed copies side by
      // side (across the seed's direction, spread over one pixel), each a little higher.
      const Eigen::Vector2d side(-d0.y(), d0.x());
      for (int copy = 0; copy < options.strands_per_seed; ++copy) {
        const double offset =
            options.strands_per_seed > 1
                ? (copy / (options.strands_per_seed - 1.0) - 0.5) * camera.pixel_size()
                : 0.0;
        const double layer = options.layer * (1 + 0.5 * copy / options.strands_per_seed);
        Strand strand;
        double arc = 0, z = 0;
        front_z(path[0], &z);
        for (size_t k = 0; k < path.size(); ++k) {
          if (k > 0) arc += (path[k] - path[k - 1]).norm();
          const Eigen::Vector2d xy = path[k] + (k > 0 ? offset : 0.0) * side;
          double surface;
          if (front_z(xy, &surface)) z = surface;
          const double lift =
              options.layer_ramp > 0 ? layer * std::min(1.0, arc / options.layer_ramp) : layer;
          Eigen::Vector3d p(xy.x(), xy.y(), z + lift);
          if (k == 0)
            p -= bust.SignedDistance(p) * bust.Normal(p);  // the root on the surface
          else if (bust.SignedDistance(p) < 0.5 * lift)
            p = bust.PushOutside(p, 0.5 * lift);
          strand.push_back(p.cast<float>());
          Disc(&added, s, camera.PointToPixel(p), options.strand_cover_px);
        }
        hair->strands.push_back(std::move(strand));
        ++stats.strands_added;
      }
    }
  return stats;
}

}  // namespace hairgan
