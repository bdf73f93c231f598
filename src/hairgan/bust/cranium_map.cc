#include "hairgan/bust/cranium_map.h"

#include <algorithm>

namespace hairgan {
namespace {

// The smoothstep blend t²(3 − 2t) of y between the two heights, and its derivative in y.
double Blend(const BustOptions& o, double y, double* slope) {
  const double h = o.cranium_narrow_top_y - o.cranium_narrow_bottom_y;
  const double t = std::clamp((y - o.cranium_narrow_bottom_y) / h, 0.0, 1.0);
  if (slope) *slope = 6 * t * (1 - t) / h;
  return t * t * (3 - 2 * t);
}

}  // namespace

bool CraniumMapIsIdentity(const BustOptions& options) {
  return options.cranium_width_scale == 1.0 && options.cranium_shift_x == 0.0;
}

double CraniumScaleAt(const BustOptions& options, double y, double* slope) {
  const double b = Blend(options, y, slope);
  if (slope) *slope *= options.cranium_width_scale - 1;
  return 1 + (options.cranium_width_scale - 1) * b;
}

double CraniumShiftAt(const BustOptions& options, double y, double* slope) {
  const double b = Blend(options, y, slope);
  if (slope) *slope *= options.cranium_shift_x;
  return options.cranium_shift_x * b;
}

Eigen::Vector3d CraniumFitMap(const BustOptions& options, const Eigen::Vector3d& q,
                              Eigen::Matrix3d* jacobian) {
  double dk = 0, dc = 0;
  const double k = CraniumScaleAt(options, q.y(), &dk);
  const double c = CraniumShiftAt(options, q.y(), &dc);
  if (jacobian) {
    *jacobian = Eigen::Matrix3d::Identity();
    (*jacobian)(0, 0) = k;
    (*jacobian)(0, 1) = q.x() * dk + dc;
  }
  return {k * q.x() + c, q.y(), q.z()};
}

Eigen::Vector3d CraniumFitUnmap(const BustOptions& options, const Eigen::Vector3d& p) {
  return {(p.x() - CraniumShiftAt(options, p.y())) / CraniumScaleAt(options, p.y()), p.y(), p.z()};
}

}  // namespace hairgan
