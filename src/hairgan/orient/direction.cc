#include "hairgan/orient/direction.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string SizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

void CheckMask(const std::vector<uint8_t>& mask, int width, int height, const char* where) {
  CheckArgument(mask.empty() || mask.size() == static_cast<size_t>(width) * height,
                std::string(where) + ": mask has " + std::to_string(mask.size()) +
                    " values, expected " + std::to_string(static_cast<size_t>(width) * height));
}

// One pyramid level: signed vectors and weights (w > 0 = known at this level).
struct Level {
  int width = 0, height = 0;
  std::vector<float> vx, vy, w;
  size_t Index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
};

Level Downsample(const Level& fine) {
  Level coarse;
  coarse.width = (fine.width + 1) / 2;
  coarse.height = (fine.height + 1) / 2;
  const size_t n = static_cast<size_t>(coarse.width) * coarse.height;
  coarse.vx.assign(n, 0.0f);
  coarse.vy.assign(n, 0.0f);
  coarse.w.assign(n, 0.0f);
  for (int v = 0; v < fine.height; ++v) {
    for (int u = 0; u < fine.width; ++u) {
      const size_t i = fine.Index(u, v);
      const size_t j = coarse.Index(u / 2, v / 2);
      coarse.vx[j] += fine.w[i] * fine.vx[i];
      coarse.vy[j] += fine.w[i] * fine.vy[i];
      coarse.w[j] += fine.w[i];
    }
  }
  for (size_t j = 0; j < n; ++j) {
    if (coarse.w[j] > 0) {
      coarse.vx[j] /= coarse.w[j];
      coarse.vy[j] /= coarse.w[j];
      coarse.w[j] *= 0.25f;
    }
  }
  return coarse;
}

// Fills the unknown pixels of `fine` from the (complete) `coarse` level, then relaxes them.
void Upsample(const Level& coarse, Level& fine, int sweeps) {
  std::vector<size_t> unknown;
  for (size_t i = 0; i < fine.w.size(); ++i) {
    if (fine.w[i] <= 0) unknown.push_back(i);
  }
  for (size_t i : unknown) {
    const int u = static_cast<int>(i % fine.width), v = static_cast<int>(i / fine.width);
    const float x = std::clamp((u + 0.5f) * 0.5f - 0.5f, 0.0f, coarse.width - 1.0f);
    const float y = std::clamp((v + 0.5f) * 0.5f - 0.5f, 0.0f, coarse.height - 1.0f);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, coarse.width - 1), y1 = std::min(y0 + 1, coarse.height - 1);
    const float fx = x - x0, fy = y - y0;
    auto sample = [&](const std::vector<float>& c) {
      return (1 - fy) * ((1 - fx) * c[coarse.Index(x0, y0)] + fx * c[coarse.Index(x1, y0)]) +
             fy * ((1 - fx) * c[coarse.Index(x0, y1)] + fx * c[coarse.Index(x1, y1)]);
    };
    fine.vx[i] = sample(coarse.vx);
    fine.vy[i] = sample(coarse.vy);
  }
  std::vector<float> next_x(unknown.size()), next_y(unknown.size());
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    ParallelFor(0, static_cast<int64_t>(unknown.size()), [&](int64_t k) {
      const size_t i = unknown[k];
      const int u = static_cast<int>(i % fine.width), v = static_cast<int>(i / fine.width);
      const size_t left = fine.Index(std::max(u - 1, 0), v);
      const size_t right = fine.Index(std::min(u + 1, fine.width - 1), v);
      const size_t up = fine.Index(u, std::max(v - 1, 0));
      const size_t down = fine.Index(u, std::min(v + 1, fine.height - 1));
      next_x[k] = 0.25f * (fine.vx[left] + fine.vx[right] + fine.vx[up] + fine.vx[down]);
      next_y[k] = 0.25f * (fine.vy[left] + fine.vy[right] + fine.vy[up] + fine.vy[down]);
    });
    for (size_t k = 0; k < unknown.size(); ++k) {
      fine.vx[unknown[k]] = next_x[k];
      fine.vy[unknown[k]] = next_y[k];
    }
  }
}

// HSV (h in degrees, s, v in [0, 1]) to RGB.
void HsvToRgb(double h, double s, double v, float* rgb) {
  h = std::fmod(std::fmod(h, 360.0) + 360.0, 360.0) / 60.0;
  const int sector = std::min(static_cast<int>(h), 5);
  const double f = h - sector;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0:
      r = v;
      g = t;
      b = p;
      break;
    case 1:
      r = q;
      g = v;
      b = p;
      break;
    case 2:
      r = p;
      g = v;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = v;
      break;
    case 4:
      r = t;
      g = p;
      b = v;
      break;
    default:
      r = v;
      g = p;
      b = q;
      break;
  }
  rgb[0] = static_cast<float>(r);
  rgb[1] = static_cast<float>(g);
  rgb[2] = static_cast<float>(b);
}

}  // namespace

DirectionField::DirectionField(int w, int h)
    : width(w),
      height(h),
      dx(static_cast<size_t>(w) * h, 0.0f),
      dy(static_cast<size_t>(w) * h, 0.0f),
      confidence(static_cast<size_t>(w) * h, 0.0f) {}

DirectionField ConstantDirectionField(int width, int height, float dx, float dy) {
  DirectionField field(width, height);
  std::fill(field.dx.begin(), field.dx.end(), dx);
  std::fill(field.dy.begin(), field.dy.end(), dy);
  return field;
}

DirectionField ResolveAmbiguity(const OrientationField& field, const DirectionField& reference,
                                float fallback_dx, float fallback_dy) {
  CheckArgument(field.width == reference.width && field.height == reference.height,
                "ResolveAmbiguity: field is " + SizeText(field.width, field.height) +
                    " but the reference is " + SizeText(reference.width, reference.height));
  DirectionField out(field.width, field.height);
  out.confidence = field.confidence;
  for (size_t i = 0; i < field.angle.size(); ++i) {
    const float cx = std::cos(field.angle[i]), cy = std::sin(field.angle[i]);
    float rx = reference.dx[i], ry = reference.dy[i];
    if (rx == 0 && ry == 0) {
      rx = fallback_dx;
      ry = fallback_dy;
    }
    const float sign = cx * rx + cy * ry < 0 ? -1.0f : 1.0f;
    out.dx[i] = sign * cx;
    out.dy[i] = sign * cy;
  }
  return out;
}

void DiffuseOptions::Check() const {
  CheckArgument(
      min_confidence >= 0 && min_confidence <= 1,
      "DiffuseOptions: min_confidence must be in [0, 1], got " + std::to_string(min_confidence));
  CheckArgument(sweeps_per_level >= 0 && sweeps_per_level <= 10000,
                "DiffuseOptions: sweeps_per_level must be in [0, 10000], got " +
                    std::to_string(sweeps_per_level));
}

DirectionField DiffuseDirections(const DiffuseOptions& options, const DirectionField& field,
                                 const std::vector<uint8_t>& mask) {
  options.Check();
  CheckMask(mask, field.width, field.height, "DiffuseDirections");
  const size_t n = static_cast<size_t>(field.width) * field.height;
  std::vector<Level> pyramid(1);
  Level& base = pyramid[0];
  base.width = field.width;
  base.height = field.height;
  base.vx = field.dx;
  base.vy = field.dy;
  base.w.assign(n, 0.0f);
  bool any_known = false;
  for (size_t i = 0; i < n; ++i) {
    const bool in_mask = mask.empty() || mask[i];
    const bool has_direction = field.dx[i] != 0 || field.dy[i] != 0;
    if (in_mask && has_direction && field.confidence[i] >= options.min_confidence) {
      base.w[i] = std::max(field.confidence[i], 1e-3f);
      any_known = true;
    }
  }
  DirectionField out = field;
  if (!any_known) return out;
  while (pyramid.back().width > 1 || pyramid.back().height > 1) {
    pyramid.push_back(Downsample(pyramid.back()));
  }
  for (size_t l = pyramid.size() - 1; l-- > 0;) {
    Upsample(pyramid[l + 1], pyramid[l], options.sweeps_per_level);
  }
  const Level& filled = pyramid[0];
  for (size_t i = 0; i < n; ++i) {
    if (!mask.empty() && !mask[i]) {
      out.dx[i] = out.dy[i] = 0.0f;
      continue;
    }
    if (filled.w[i] > 0) continue;  // known: unchanged
    const float length = std::hypot(filled.vx[i], filled.vy[i]);
    if (length > 1e-6f) {
      out.dx[i] = filled.vx[i] / length;
      out.dy[i] = filled.vy[i] / length;
    }
  }
  return out;
}

Maps EncodeMaps(const DirectionField& field, const std::vector<uint8_t>& mask,
                const std::vector<float>& depth) {
  CheckMask(mask, field.width, field.height, "EncodeMaps");
  const size_t n = static_cast<size_t>(field.width) * field.height;
  CheckArgument(depth.empty() || depth.size() == n, "EncodeMaps: depth has " +
                                                        std::to_string(depth.size()) +
                                                        " values, expected " + std::to_string(n));
  Maps maps(4, field.height, field.width);
  for (size_t i = 0; i < n; ++i) {
    if (mask.empty() || mask[i]) {
      maps.data[i] = std::clamp((field.dx[i] + 1.0f) * 0.5f, 0.0f, 1.0f);
      maps.data[n + i] = std::clamp((field.dy[i] + 1.0f) * 0.5f, 0.0f, 1.0f);
      maps.data[2 * n + i] = std::clamp(field.confidence[i], 0.0f, 1.0f);
    }
    if (!depth.empty()) maps.data[3 * n + i] = std::clamp(depth[i], 0.0f, 1.0f);
  }
  return maps;
}

DirectionField DecodeMaps(const Maps& maps, std::vector<uint8_t>* mask) {
  CheckArgument(maps.channels >= 3,
                "DecodeMaps: need at least 3 channels, got " + std::to_string(maps.channels));
  DirectionField field(maps.width, maps.height);
  const size_t n = static_cast<size_t>(maps.width) * maps.height;
  if (mask) mask->assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const float r = maps.data[i], g = maps.data[n + i];
    if (r <= 0 && g <= 0) continue;
    const float x = 2 * r - 1, y = 2 * g - 1;
    const float length = std::hypot(x, y);
    if (length > 1e-6f) {
      field.dx[i] = x / length;
      field.dy[i] = y / length;
    }
    field.confidence[i] = maps.data[2 * n + i];
    if (mask) (*mask)[i] = 1;
  }
  return field;
}

Image DirectionColorView(const DirectionField& field, const std::vector<uint8_t>& mask,
                         bool use_confidence) {
  CheckMask(mask, field.width, field.height, "DirectionColorView");
  Image image(field.width, field.height, 3);
  for (size_t i = 0; i < field.dx.size(); ++i) {
    if ((!mask.empty() && !mask[i]) || (field.dx[i] == 0 && field.dy[i] == 0)) continue;
    const double hue = std::atan2(field.dy[i], field.dx[i]) * 180.0 / kPi;
    HsvToRgb(hue, 1.0, use_confidence ? field.confidence[i] : 1.0, &image.pixels[i * 3]);
  }
  return image;
}

Image OrientationColorView(const OrientationField& field, const std::vector<uint8_t>& mask,
                           bool use_confidence) {
  CheckMask(mask, field.width, field.height, "OrientationColorView");
  Image image(field.width, field.height, 3);
  for (size_t i = 0; i < field.angle.size(); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    const double hue = 2.0 * field.angle[i] * 180.0 / kPi;
    HsvToRgb(hue, 1.0, use_confidence ? field.confidence[i] : 1.0, &image.pixels[i * 3]);
  }
  return image;
}

}  // namespace hairgan
