// Random appearance of the training renders (render.h RandomRenderOptions): hair shades with
// their frequencies, light, highlights, skin and background.
#include <algorithm>
#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/render/render.h"

namespace hairgan {

namespace {

struct ShadeSpec {
  HairShade shade;
  const char* name;
  double probability;
  Eigen::Vector3f center;  // sRGB
  double spread;           // relative brightness std-dev
};

// Typical sRGB hair colours, loosely after measured hair reflectance charts (e.g. the
// Fischer–Saller scale): black and dark brown dominate worldwide, then browns, blond, red, grey.
const ShadeSpec kShades[] = {
    {HairShade::kBlack, "black", 0.30, {0.06f, 0.05f, 0.05f}, 0.25},
    {HairShade::kDarkBrown, "dark brown", 0.25, {0.17f, 0.11f, 0.07f}, 0.20},
    {HairShade::kBrown, "brown", 0.16, {0.33f, 0.21f, 0.12f}, 0.15},
    {HairShade::kLightBrown, "light brown", 0.09, {0.50f, 0.36f, 0.22f}, 0.12},
    {HairShade::kBlond, "blond", 0.08, {0.78f, 0.64f, 0.42f}, 0.10},
    {HairShade::kRed, "red", 0.05, {0.55f, 0.22f, 0.10f}, 0.15},
    {HairShade::kGrey, "grey", 0.07, {0.66f, 0.65f, 0.63f}, 0.15},
};

const ShadeSpec& Spec(HairShade shade) {
  for (const ShadeSpec& s : kShades) {
    if (s.shade == shade) return s;
  }
  throw InvalidArgument("unknown hair shade " + std::to_string(static_cast<int>(shade)));
}

}  // namespace

std::string HairShadeName(HairShade shade) { return Spec(shade).name; }

HairShade RandomHairShade(Rng& rng) {
  double u = rng.Uniform();
  for (const ShadeSpec& s : kShades) {
    if (u < s.probability) return s.shade;
    u -= s.probability;
  }
  return kShades[0].shade;  // rounding: probabilities sum to 1
}

Eigen::Vector3f RandomHairColor(HairShade shade, Rng& rng) {
  const ShadeSpec& spec = Spec(shade);
  const double brightness = std::clamp(1.0 + spec.spread * rng.Normal(), 0.5, 1.5);
  Eigen::Vector3f c;
  for (int i = 0; i < 3; ++i) {
    const double tint = 1.0 + 0.04 * rng.Normal();  // small hue variation per channel
    c[i] = static_cast<float>(std::clamp(spec.center[i] * brightness * tint, 0.0, 1.0));
  }
  return c;
}

RenderOptions RandomRenderOptions(Rng& rng, const RenderOptions& base) {
  RenderOptions o = base;
  const HairShade shade = RandomHairShade(rng);
  o.hair_color = RandomHairColor(shade, rng);
  const double azimuth = rng.Uniform(-70.0, 70.0) * M_PI / 180.0;    // about +y, 0 = camera
  const double elevation = rng.Uniform(-10.0, 65.0) * M_PI / 180.0;  // above the horizon
  o.light_direction = {std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                       std::cos(elevation) * std::cos(azimuth)};
  o.ambient = rng.Uniform(0.12, 0.35);
  o.diffuse = rng.Uniform(0.55, 0.95);
  // Dark hair shows relatively stronger highlights; keep them visible but not blown out.
  o.specular_strength = rng.Uniform(0.05, 0.45);
  o.specular_exponent = std::exp(rng.Uniform(std::log(80.0), std::log(600.0)));
  o.specular_shift = rng.Uniform(-0.10, 0.15);
  o.secondary_strength = rng.Bernoulli(0.7) ? rng.Uniform(0.05, 0.4) : 0.0;
  o.secondary_exponent = rng.Uniform(8.0, 40.0);
  o.secondary_shift = rng.Uniform(-0.25, -0.05);
  o.strand_jitter = rng.Uniform(0.05, 0.25);
  o.root_darkening = rng.Uniform(0.1, 0.5);
  o.depth_darkening = rng.Uniform(0.3, 0.8);
  o.depth_darkening_scale = rng.Uniform(0.008, 0.03);
  o.strand_seed = rng.NextU64();
  // Skin from light to dark (sRGB), with small variation.
  const double tone = rng.Uniform();
  const Eigen::Vector3f light_skin(0.92f, 0.76f, 0.66f), dark_skin(0.36f, 0.24f, 0.18f);
  o.skin_color = (light_skin + static_cast<float>(tone) * (dark_skin - light_skin));
  // Backgrounds: a grey level with a small tint.
  const double grey = rng.Uniform(0.05, 0.9);
  for (int i = 0; i < 3; ++i) {
    o.background[i] = static_cast<float>(std::clamp(grey + rng.Uniform(-0.05, 0.05), 0.0, 1.0));
  }
  return o;
}

}  // namespace hairgan
