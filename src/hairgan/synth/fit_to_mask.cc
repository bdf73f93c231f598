#include "hairgan/synth/fit_to_mask.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/synth/front_view.h"

namespace hairgan {

void FitOptions::Check() const {
  CheckArgument(angle_bins >= 8 && angle_bins <= 1440, "fit: angle_bins must be in [8, 1440]");
  CheckArgument(smoothing_degrees >= 0 && smoothing_degrees <= 90,
                "fit: smoothing_degrees must be in [0, 90]");
  CheckArgument(min_scale > 0 && min_scale <= 1, "fit: min_scale must be in (0, 1]");
  CheckArgument(max_scale >= 1, "fit: max_scale must be >= 1");
  CheckArgument(max_shift > 0, "fit: max_shift must be > 0 m");
  CheckArgument(root_ramp >= 0, "fit: root_ramp must be >= 0 m");
  CheckArgument(bust_margin >= 0, "fit: bust_margin must be >= 0 m");
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Circular Gaussian smoothing of per-bin values, weighted by `weight` (0 = no value).
std::vector<double> SmoothCircular(const std::vector<double>& value,
                                   const std::vector<double>& weight, double sigma_bins) {
  const int n = static_cast<int>(value.size());
  if (sigma_bins <= 0) return value;
  const int reach = std::min(n / 2, static_cast<int>(std::ceil(3 * sigma_bins)));
  std::vector<double> out(n, 1.0);
  for (int k = 0; k < n; ++k) {
    double sum = 0, total = 0;
    for (int d = -reach; d <= reach; ++d) {
      const int j = ((k + d) % n + n) % n;
      const double g = std::exp(-0.5 * d * d / (sigma_bins * sigma_bins)) * weight[j];
      sum += g * value[j];
      total += g;
    }
    if (total > 0) out[k] = sum / total;
  }
  return out;
}

}  // namespace

FitStats FitStrandsToMask(const FitOptions& options, const Maps& maps, const Bust& bust,
                          HairModel* hair) {
  options.Check();
  synth_internal::CheckFrontViewMaps(maps, "fit");
  FitStats stats;
  if (!options.enabled) return stats;
  const int s = maps.width, bins = options.angle_bins;
  const ImageCamera camera(s);
  const Eigen::Vector3d head = bust.HeadCenter();
  const Eigen::Vector2d c(head.x(), head.y());
  auto bin_of = [&](const Eigen::Vector2d& d) {
    const double a = std::atan2(d.y(), d.x());  // (−π, π]
    return std::min(bins - 1, static_cast<int>(std::floor((a + kPi) / (2 * kPi) * bins)));
  };
  auto on_bust = [&](const Eigen::Vector2d& xy) {
    int u, v;
    return synth_internal::PixelOf(camera, s, {xy.x(), xy.y(), 0.0}, &u, &v) &&
           maps.at(3, v, u) > 0;
  };

  // r_mask: farthest mask pixel per direction.
  std::vector<double> r_mask(bins, 0.0), r_hair(bins, 0.0), r_head(bins, 0.0);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      if (synth_internal::MaskAt(maps, u, v)) {
        const Eigen::Vector2d d = camera.PixelCenter(u, v) - c;
        double& r = r_mask[bin_of(d)];
        r = std::max(r, d.norm());
      }
  // r_head: a ray from the centre until it first leaves the bust's silhouette.
  const double step = camera.pixel_size();
  for (int k = 0; k < bins; ++k) {
    const double a = -kPi + (k + 0.5) * 2 * kPi / bins;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    double r = 0;
    while (r < 2.0 * ModelBox::Size().x() && on_bust(c + r * dir)) r += step;
    r_head[k] = r;
  }
  // r_hair: farthest strand point seen.
  for (const Strand& strand : hair->strands)
    for (const Eigen::Vector3f& p : strand) {
      int u, v;
      if (!synth_internal::PixelOf(camera, s, p.cast<double>(), &u, &v)) continue;
      if (synth_internal::HiddenByBust(maps, u, v, p.z(), 0.002)) continue;
      const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.y()) - c;
      double& r = r_hair[bin_of(d)];
      r = std::max(r, d.norm());
    }

  // scale(θ), defined where the hair passes the head's outline.
  std::vector<double> scale(bins, 1.0), weight(bins, 0.0);
  const double min_width = 2 * step;
  for (int k = 0; k < bins; ++k) {
    const double hair_width = r_hair[k] - r_head[k];
    if (hair_width < min_width || r_mask[k] <= 0) continue;
    scale[k] =
        std::clamp((r_mask[k] - r_head[k]) / hair_width, options.min_scale, options.max_scale);
    weight[k] = 1;
  }
  const std::vector<double> smooth =
      SmoothCircular(scale, weight, options.smoothing_degrees / (360.0 / bins));
  int defined = 0;
  stats.mean_scale = 0;
  for (int k = 0; k < bins; ++k)
    if (weight[k] > 0) {
      stats.mean_scale += smooth[k];
      ++defined;
    }
  stats.mean_scale = defined ? stats.mean_scale / defined : 1.0;

  // Move the points beyond the head's outline, blended in from the root.
  for (Strand& strand : hair->strands) {
    double arc = 0;
    Eigen::Vector3f grown_previous = strand.empty() ? Eigen::Vector3f::Zero() : strand[0];
    for (size_t i = 1; i < strand.size(); ++i) {
      arc += (strand[i] - grown_previous).norm();  // along the strand as grown
      grown_previous = strand[i];
      Eigen::Vector3d p = strand[i].cast<double>();
      const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.y()) - c;
      const double r = d.norm();
      if (r <= 0) continue;
      const int k = bin_of(d);
      if (r <= r_head[k]) continue;
      const double blend = options.root_ramp > 0 ? std::min(1.0, arc / options.root_ramp) : 1.0;
      const double target = r_head[k] + (r - r_head[k]) * smooth[k];
      const double shift = std::clamp(blend * (target - r), -options.max_shift, options.max_shift);
      if (std::abs(shift) < 1e-7) continue;
      p.head<2>() += shift / r * d;
      if (bust.SignedDistance(p) < options.bust_margin)
        p = bust.PushOutside(p, options.bust_margin);
      strand[i] = p.cast<float>();
      ++stats.points_moved;
      stats.largest_shift = std::max(stats.largest_shift, std::abs(shift));
    }
  }
  return stats;
}

}  // namespace hairgan
