#include "hairgan/photo/growth_prior.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {

void GrowthPriorOptions::Check() const {
  CheckArgument(crown_height >= 0 && crown_height <= 1.2,
                "growth prior crown_height must be in [0, 1.2]");
  CheckArgument(blend_top_m > blend_bottom_m,
                "growth prior blend_top_m must be greater than blend_bottom_m");
}

DirectionField GrowthPrior(const GrowthPriorOptions& options, const Bust& posed_bust, int size) {
  options.Check();
  CheckArgument(size >= 1, "GrowthPrior: size must be ≥ 1");
  const Eigen::Vector3d centre = posed_bust.HeadCenter();
  const Eigen::Vector3d up = posed_bust.pose().linear() * Eigen::Vector3d::UnitY();
  // Head top: first hit coming down the head's up axis from 0.5 m above the centre.
  const std::optional<double> hit = posed_bust.RayCast(centre + 0.5 * up, -up, 0.5);
  const double top = hit ? 0.5 - *hit : 0.12;
  const Eigen::Vector3d crown3 = centre + options.crown_height * top * up;
  const Eigen::Vector2d crown(crown3.x(), crown3.y());
  const Eigen::Vector2d centre2(centre.x(), centre.y());
  Eigen::Vector2d up2(up.x(), up.y());
  up2 = up2.norm() > 1e-6 ? up2.normalized() : Eigen::Vector2d(0, 1);

  const ImageCamera camera(size);
  DirectionField field(size, size);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const Eigen::Vector2d p = camera.PixelCenter(u, v);
      Eigen::Vector2d out = p - crown;
      out = out.norm() > 1e-9 ? out.normalized() : Eigen::Vector2d(0, -1);
      const double h = (p - centre2).dot(up2);
      double b = (options.blend_top_m - h) / (options.blend_top_m - options.blend_bottom_m);
      b = std::clamp(b, 0.0, 1.0);
      b = b * b * (3 - 2 * b);
      Eigen::Vector2d ref = (1 - b) * out + b * Eigen::Vector2d(0, -1);
      ref = ref.norm() > 1e-9 ? ref.normalized() : Eigen::Vector2d(0, -1);
      const size_t i = static_cast<size_t>(v) * size + u;
      field.dx[i] = static_cast<float>(ref.x());
      field.dy[i] = static_cast<float>(ref.y());
      field.confidence[i] = 1.0f;
    }
  return field;
}

}  // namespace hairgan
