#include "hairgan/photo/cranium_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hairgan/bust/cranium_map.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {

using Eigen::Vector2d;
using Eigen::Vector3d;

void CraniumFitOptions::Check() const {
  CheckArgument(hair_m >= 0 && hair_m <= 0.03,
                "CraniumFitOptions: hair_m must lie in [0, 0.03] m, got " + std::to_string(hair_m));
  const double ramp_top = BustOptions{}.cranium_narrow_top_y;
  CheckArgument(bottom_y >= ramp_top && bottom_y < top_y,
                "CraniumFitOptions: need " + std::to_string(ramp_top) +
                    " (where the bust's narrowing is complete) <= bottom_y < top_y, got " +
                    std::to_string(bottom_y) + ", " + std::to_string(top_y));
  CheckArgument(rows >= 1, "CraniumFitOptions: rows must be ≥ 1, got " + std::to_string(rows));
  CheckArgument(
      min_scale > 0.8 && min_scale <= 1,
      "CraniumFitOptions: min_scale must lie in (0.8, 1], got " + std::to_string(min_scale));
  CheckArgument(
      max_shift_m >= 0 && max_shift_m <= 0.03,
      "CraniumFitOptions: max_shift_m must lie in [0, 0.03], got " + std::to_string(max_shift_m));
  CheckArgument(min_hair_for_shift >= 0 && min_hair_for_shift <= 1,
                "CraniumFitOptions: min_hair_for_shift must lie in [0, 1], got " +
                    std::to_string(min_hair_for_shift));
}

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Distances (pixels) along one side of a row, from the head's centre line outward.
struct SideWalk {
  bool measured = false;
  double bust = 0;           // the last step inside the bust silhouette, contiguous from the centre
  double outline = 0;        // the outline's edge: its last step before a gap beyond the bust
  int inside = 0, hair = 0;  // steps inside the bust, and of them on the hair mask
};

}  // namespace

CraniumFit FitCranium(const CraniumFitOptions& options, const Bust& posed_bust,
                      const std::vector<float>& bust_depth, const Image& outline,
                      const std::vector<uint8_t>& mask, const std::vector<uint8_t>& coverage) {
  options.Check();
  CraniumFit fit;
  if (!options.enabled) return fit;
  const int s = static_cast<int>(std::lround(std::sqrt(static_cast<double>(bust_depth.size()))));
  const size_t n = static_cast<size_t>(s) * s;
  CheckArgument(s >= 16 && bust_depth.size() == n,
                "FitCranium: the bust depth map must be S × S with S ≥ 16, got " +
                    std::to_string(bust_depth.size()) + " values");
  const bool use_matte = !outline.pixels.empty();
  const std::string size = std::to_string(s) + " × " + std::to_string(s);
  CheckArgument(!use_matte || (outline.width == s && outline.height == s && outline.channels == 1),
                "FitCranium: the outline must be " + size + ", 1 channel, got " +
                    std::to_string(outline.width) + " × " + std::to_string(outline.height) + " × " +
                    std::to_string(outline.channels));
  CheckArgument(use_matte || mask.size() == n, "FitCranium: the mask must have " + size +
                                                   " values, got " + std::to_string(mask.size()));
  CheckArgument(
      coverage.empty() || coverage.size() == n,
      "FitCranium: coverage must have " + size + " values, got " + std::to_string(coverage.size()));

  const ImageCamera camera(s);
  const Eigen::Isometry3d& pose = posed_bust.pose();
  // The head's horizontal in the image: the bust's x axis, projected.
  const Vector2d across = ImageCamera::DirectionToImage(pose.linear() * Vector3d::UnitX());
  if (across.norm() < 0.5) return fit;  // a head turned so far that its width is not seen
  const Vector2d dir = across.normalized();
  const double centre_z = (pose.inverse() * posed_bust.HeadCenter()).z();
  const double step = 0.5;                                   // pixels
  const double reach = 0.04 / camera.pixel_size();           // beyond the bust edge, pixels
  const double hair = options.hair_m / camera.pixel_size();  // pixels
  auto pixel = [&](const Vector2d& uv, size_t* index) {
    const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
    if (u < 0 || v < 0 || u >= s || v >= s) return false;
    *index = static_cast<size_t>(v) * s + u;
    return true;
  };
  auto walk = [&](const Vector2d& centre, double sign) {
    SideWalk w;
    size_t i = 0;
    double t = 0;
    while (pixel(centre + sign * t * dir, &i) && bust_depth[i] > 0) {
      ++w.inside;
      w.hair += !mask.empty() && mask[i] != 0;
      t += step;
    }
    if (t == 0) return w;
    w.bust = t - step;
    // The outline's edge: the last outline pixel before a gap of more than kGap pixels beyond the
    // bust's edge (a gap inside the bust is allowed: a hair mask's bare forehead).
    constexpr double kGap = 2;
    for (double u = 0; u <= w.bust + reach; u += step) {
      if (!pixel(centre + sign * u * dir, &i)) return w;  // the band leaves the image
      if (!coverage.empty() && !coverage[i] && u <= w.bust + hair) return w;
      const bool in = use_matte ? outline.pixels[i] > 0.5f : mask[i] != 0;
      if (in) w.outline = u;
      if (u > w.bust && u - std::max(w.outline, w.bust) > kGap) break;
    }
    w.measured = w.outline > 0;
    return w;
  };

  std::vector<double> scales, shifts, right_margins, left_margins;
  int inside = 0, on_hair = 0;
  for (int k = 0; k < options.rows; ++k) {
    const double y = options.rows == 1 ? 0.5 * (options.bottom_y + options.top_y)
                                       : options.bottom_y + (options.top_y - options.bottom_y) * k /
                                                                (options.rows - 1);
    const Vector2d centre = camera.PointToPixel(pose * Vector3d(0, y, centre_z));
    const SideWalk right = walk(centre, -1), left = walk(centre, +1);  // subject's right = −x
    inside += right.inside + left.inside;
    on_hair += right.hair + left.hair;
    if (!right.measured && !left.measured) continue;
    const double half = 0.5 * (right.bust + left.bust);
    if (half <= 0) continue;
    // The head's width: the mean of the two sides' margins (a head off the bust's centre line, or
    // turned, has more on one side and less on the other); a side not seen (outside the photo,
    // nothing of the outline there) counts as the other.
    const double margin_right = right.outline - right.bust, margin_left = left.outline - left.bust;
    const double margin = right.measured && left.measured ? 0.5 * (margin_right + margin_left)
                          : right.measured                ? margin_right
                                                          : margin_left;
    scales.push_back(1 - std::max(0.0, hair - margin) / half);
    // The head's place: a side with less than `hair` beside the bust takes what the other side has
    // beyond the mean, up to `hair` (a head off the bust's centre line). Moving the cranium by c
    // along x changes the right margin by +c and the left by −c.
    if (right.measured && left.measured) {
      const double lacking = hair - std::min(margin_right, margin_left);
      const double offset = 0.5 * (margin_left - margin_right);  // the outline's centre, along x
      shifts.push_back(lacking > 0 ? std::copysign(std::min(std::abs(offset), lacking), offset)
                                   : 0);
    }
    if (right.measured) right_margins.push_back(margin_right * camera.pixel_size());
    if (left.measured) left_margins.push_back(margin_left * camera.pixel_size());
  }
  fit.rows_measured = static_cast<int>(scales.size());
  if (scales.empty()) return fit;
  fit.scale = std::clamp(Median(scales), options.min_scale, 1.0);
  // The cranium moves only under hair: where the mask leaves most of the bust's rows bare (a bald
  // head, a cap), the outline is not the hair's and the moved cranium would show. Image pixels
  // along the projected x axis → metres along the bust's x axis.
  fit.hair_on_bust = inside > 0 ? double(on_hair) / inside : 0;
  if (!shifts.empty() && fit.hair_on_bust >= options.min_hair_for_shift)
    fit.shift_m = std::clamp(Median(shifts) * camera.pixel_size() / across.norm(),
                             -options.max_shift_m, options.max_shift_m);
  if (!right_margins.empty()) fit.margin_right_m = Median(right_margins);
  if (!left_margins.empty()) fit.margin_left_m = Median(left_margins);
  return fit;
}

std::string DescribeCraniumFit(const CraniumFit& fit) {
  if (fit.rows_measured == 0) return "bust cranium: as given (the head's width not measured)";
  auto side = [](double margin) {
    char text[32];
    if (std::isnan(margin)) return std::string("not seen");
    std::snprintf(text, sizeof(text), "%.1f mm", 1000 * margin);
    return std::string(text);
  };
  char margins[160];
  std::snprintf(margins, sizeof(margins),
                "the head in the photo leaves %s / %s beside the bust's temples, right / left",
                side(fit.margin_right_m).c_str(), side(fit.margin_left_m).c_str());
  char width[64] = "", shift[64] = "";
  if (fit.scale < 1) std::snprintf(width, sizeof(width), "%.3f of the USC head's width", fit.scale);
  if (fit.shift_m != 0)
    std::snprintf(shift, sizeof(shift), "%smoved %.1f mm to the %s", fit.scale < 1 ? ", " : "",
                  1000 * std::abs(fit.shift_m), fit.shift_m > 0 ? "left" : "right");
  char line[320];
  std::snprintf(line, sizeof(line), "bust cranium: %s%s%s (%s)", width, shift,
                fit.Fitted() ? "" : "as given", margins);
  return line;
}

bool CraniumFit::Fitted() const { return !CraniumMapIsIdentity(FittedBustOptions(*this)); }

BustOptions FittedBustOptions(const CraniumFit& fit) {
  BustOptions o;
  o.cranium_width_scale = fit.scale;
  o.cranium_shift_x = fit.shift_m;
  return o;
}

}  // namespace hairgan
