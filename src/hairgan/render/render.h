// Strand rasteriser: an orthographic picture of a hair model (and the bust under it) in the camera
// of DESIGN.md §2, with the per-pixel maps the dataset stage needs (hair mask, projected growth
// direction, hair depth).
//
// Camera: core/model_space.h ImageCamera. S × S pixels, looking along −z (the face looks at the
// camera), image plane = front face of the model box; pixel (u, v) (u = column, v = row, row 0 at
// the TOP) covers x = org.x + (u + 0.5)·W_box/S, y = y_max − (v + 0.5)·H_box/S. Larger z is nearer.
//
// Hair: every strand segment is drawn as an anti-aliased line, a strip `hair_width_px · S/1024`
// pixels wide whose exact area coverage of each pixel square is its opacity there (so thin lines
// at small S are fainter, not wider, and a line's total opacity is width × length at any angle).
// Segments are composited back to front (sorted by depth per 32 × 32 tile) over the bust and
// background, and fragments behind the bust surface are discarded. Shading is Kajiya–Kay style:
// diffuse sin(T, L), a primary specular highlight sin(T, H)^p (H = half vector of light and view),
// and an optional secondary highlight tinted by the hair colour (Marschner's TRT lobe); both
// highlights use tangents tilted along the hair "shell" normal (away from `head_center`), as in
// Scheuermann's strand shader. Strands facing away from the light (shell normal · L < 0) are
// darker.
//
// Bust: its triangle mesh is rasterised with a z-buffer (Lambert shading of interpolated vertex
// normals, `skin_color` albedo) under the hair.
//
// Colours: options hold sRGB colours in [0, 1]; shading is done in linear light and the output
// colour image is sRGB-encoded again, so it can be written to PNG as is.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "hairgan/core/random.h"
#include "hairgan/core/types.h"

namespace hairgan {

class Bust;
struct TriangleMesh;

struct RenderOptions {
  int size = 512;  // S: output images are S × S pixels, ≥ 1

  // Hair geometry.
  double hair_width_px = 1.0;  // line width in pixels AT S = 1024 (scaled by S/1024), (0, 16]
  double max_piece_px = 8.0;  // longer projected segments are split into pieces of ≤ this, px, ≥ 1

  // Hair material (sRGB colour, factors in linear light).
  Eigen::Vector3f hair_color{0.36f, 0.23f, 0.14f};  // base colour, sRGB [0, 1] (default: brown)
  double ambient = 0.25;                            // ambient factor, [0, 2]
  double diffuse = 0.75;                            // Kajiya–Kay diffuse factor, [0, 2]
  double specular_strength = 0.25;                  // primary (white) highlight factor, [0, 4]
  double specular_exponent = 200.0;                 // primary highlight sharpness, [1, 10000]
  double specular_shift = 0.05;      // primary highlight: tangent tilted by this times the hair
                                     // shell normal (away from head_center), [-1, 1]
  double secondary_strength = 0.20;  // secondary (hair-coloured) highlight factor, [0, 4]; 0 = off
  double secondary_exponent = 20.0;  // secondary highlight sharpness, [1, 10000]
  double secondary_shift = -0.10;  // secondary highlight tangent tilt (as specular_shift), [-1, 1]
  double strand_jitter = 0.12;     // std-dev of the per-strand brightness factor, [0, 1]
  double root_darkening = 0.35;    // roots are this much darker, fading out over the first
                                   // `root_fade` of the strand length, [0, 1]
  double root_fade = 0.3;          // fraction of strand length, (0, 1]
  uint64_t strand_seed = 1;        // seed of the per-strand brightness jitter
  // Self-shadowing approximation: hair lying Δz behind the front surface of the hair (estimated on
  // a coarse ~128 × 128 grid of front-most hair depths, at each piece's midpoint) is darkened by
  // the factor 1 − depth_darkening · (1 − exp(−Δz / depth_darkening_scale)).
  double depth_darkening = 0.6;          // [0, 1]; 0 = off
  double depth_darkening_scale = 0.015;  // m, (0, 1]

  // Light: a directional light (direction TOWARDS the light, model space, need not be unit; the
  // default comes from the upper left of the picture, in front of the face).
  Eigen::Vector3d light_direction{-0.35, 0.55, 1.0};
  // Centre the hair "shell" normals point away from (for the highlight shifts), model space, m.
  // Default: the centre of the USC / procedural head. RenderViews moves it with the model.
  Eigen::Vector3d head_center{0.0, 1.72, 0.0};

  // Bust and background.
  bool draw_bust = true;      // false: the bust is not drawn (background shows through), but it
                              // still hides hair behind it when `bust_occludes` is true
  bool bust_occludes = true;  // hide hair fragments behind the bust surface
  double bust_depth_bias = 0.0005;  // m; a hair fragment is hidden when it lies more
                                    // than this behind the bust surface, [0, 0.05]
  Eigen::Vector3f skin_color{0.80f, 0.62f, 0.52f};  // bust albedo, sRGB [0, 1]
  double skin_ambient = 0.30;                       // bust ambient factor, [0, 2]
  Eigen::Vector3f background{0.40f, 0.42f, 0.46f};  // background colour, sRGB [0, 1]

  // Throws InvalidArgument naming the field when a value lies outside its range.
  void Check() const;
};

// Outputs of RenderStrands; every image is S × S, row 0 at the top (core/types.h Image, HWC).
struct RenderResult {
  // RGB, sRGB-encoded, every sample in [0, 1]: hair over bust over background.
  Image color;
  // 1 channel: hair coverage (opacity) in [0, 1] after compositing all visible fragments; 0 exactly
  // where no visible hair fragment touches the pixel. A binary mask is `mask > 0.5`.
  Image mask;
  // 2 channels (dx, dy): unit 2D growth direction (root → tip) of the FRONT-MOST visible strand at
  // the pixel, in model-space axes (x right, y UP; image v grows downwards, so the image-space
  // direction is (dx, −dy)). "Front-most" = largest z among fragments whose centre line passes
  // within max(half the line width, half a pixel) of the pixel centre; where only anti-aliasing
  // fringes touch the pixel, the front-most fringe. (0, 0) exactly where mask == 0.
  Image direction;
  // 2 channels: the undirected orientation of all the hair SEEN at the pixel, as a doubled-angle
  // vector (cos 2θ, sin 2θ) of the model-axes angle θ composited like the colour (each fragment's
  // vector weighted by its visible share, coverage × the transmittance of the fragments in front
  // of it; the background contributes (0, 0)). Its angle atan2(·)/2 is the mean orientation of
  // what the picture shows, its length is ≤ the mask value (shorter where crossing strands
  // disagree). (0, 0) where mask == 0.
  Image seen_orientation;
  // 1 channel: depth of that same front-most fragment, (z − z_min) / D_box of the model box (nearer
  // is brighter, as the bust depth channel of DESIGN.md §3); 0 where mask == 0.
  Image depth;
  // 1 channel: 1 where the bust is seen (and drawn), else 0 (hair does not affect it).
  Image bust_mask;
};

// Renders a hair model (strands with < 2 points are skipped) and, when `bust_mesh` is not null, the
// bust mesh (model space, posed). Strand points may lie outside the model box; they are clipped by
// the image borders. Deterministic for given options and inputs, independent of the thread count.
// Runs on ThreadCount() threads (core/threads.h).
RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair,
                           const TriangleMesh* bust_mesh);
// Same with a bust (its Mesh(); null = no bust).
RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair, const Bust* bust);
// Hair only, no bust.
RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair);

// Hair colours of RandomRenderOptions, with their probabilities (random_appearance.cc holds the
// table).
enum class HairShade { kBlack, kDarkBrown, kBrown, kLightBrown, kBlond, kRed, kGrey };
std::string HairShadeName(HairShade shade);
// A random sRGB hair colour of one shade (jittered around the shade's centre).
Eigen::Vector3f RandomHairColor(HairShade shade, Rng& rng);
// A shade drawn with realistic frequencies (black 30 %, dark brown 25 %, brown 16 %, light brown 9
// %, blond 8 %, red 5 %, grey 7 %).
HairShade RandomHairShade(Rng& rng);

// Random appearance for one training sample: hair colour (RandomHairShade), light direction (from
// the front hemisphere: azimuth within ±70° of the view axis, elevation −10° … 65°), specular
// strength, exponents and shifts, ambient, strand jitter, skin tone, background colour and the
// strand seed. Geometry fields (size, hair_width_px, …) keep the values of `base`.
// Deterministic for the Rng state.
RenderOptions RandomRenderOptions(Rng& rng, const RenderOptions& base = {});

// sRGB ↔ linear conversions of one sample (IEC 61966-2-1), inputs clamped to [0, 1].
float SrgbToLinear(float c);
float LinearToSrgb(float c);

}  // namespace hairgan
