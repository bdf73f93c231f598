// The strand rasteriser (render.h): strand segments cut into pieces, binned into tiles, sorted by
// depth and composited with exact strip coverage over the bust pass (bust_raster.h). The random
// appearance of training renders is in random_appearance.cc.
#include "hairgan/render/render.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"
#include "hairgan/render/bust_raster.h"

namespace hairgan {

namespace {

using render_internal::BustLayer;
using render_internal::kNoDepth;
using render_internal::RasteriseBust;

constexpr int kTile = 32;  // hair pass works on kTile × kTile pixel tiles

// One projected piece of a strand segment (32 bytes: a 10k × 100 model makes ~1M of them).
struct Piece {
  float u0, v0;     // continuous pixel coordinates of the first end
  float eu, ev;     // second end − first end, px (computed in double: the direction is exact)
  float z0, z1;     // model-space z of the ends
  uint16_t rgb[3];  // linear colour, clamped to [0, 1], × 65535
  uint16_t unused;
};
static_assert(sizeof(Piece) == 32, "Piece should stay small");

constexpr float kColorScale = 65535.0f;

// A fixed-size array whose elements are left uninitialised: the large per-render buffers are
// written in parallel right away, so zero-filling them first (and taking every page fault on one
// thread) would only add serial time.
template <typename T>
class UninitializedArray {
 public:
  explicit UninitializedArray(size_t n) : data_(new T[n]), size_(n) {}
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[]> data_;
  size_t size_;
};

std::string Range(const char* field, double value, const char* range) {
  return std::string("RenderOptions.") + field + " = " + std::to_string(value) + " is outside " +
         range;
}

void CheckIn(const char* field, double value, double lo, double hi, const char* range) {
  CheckArgument(std::isfinite(value) && value >= lo && value <= hi, Range(field, value, range));
}

void CheckColor(const char* field, const Eigen::Vector3f& c) {
  for (int i = 0; i < 3; ++i) {
    CheckArgument(std::isfinite(c[i]) && c[i] >= 0 && c[i] <= 1,
                  std::string("RenderOptions.") + field + " has a component " +
                      std::to_string(c[i]) + " outside [0, 1]");
  }
}

Eigen::Vector3f ToLinear(const Eigen::Vector3f& c) {
  return {SrgbToLinear(c[0]), SrgbToLinear(c[1]), SrgbToLinear(c[2])};
}

// Constants of the hair shading, derived once from the options.
struct HairShading {
  Eigen::Vector3d light, half;  // unit vectors towards the light, and half vector with the view
  Eigen::Vector3d head_center;
  Eigen::Vector3f base;  // linear albedo
  double ambient, diffuse, spec, spec_exp, spec_shift, sec, sec_exp, sec_shift;
  double root_darkening, root_fade;

  explicit HairShading(const RenderOptions& o) {
    light = o.light_direction.normalized();
    half = (light + Eigen::Vector3d::UnitZ()).normalized();
    head_center = o.head_center;
    base = ToLinear(o.hair_color);
    ambient = o.ambient;
    diffuse = o.diffuse;
    spec = o.specular_strength;
    spec_exp = o.specular_exponent;
    spec_shift = o.specular_shift;
    sec = o.secondary_strength;
    sec_exp = o.secondary_exponent;
    sec_shift = o.secondary_shift;
    root_darkening = o.root_darkening;
    root_fade = o.root_fade;
  }

  // Linear colour of a strand piece with unit tangent t at point p; `brightness` scales it all.
  Eigen::Vector3f Shade(const Eigen::Vector3d& t, const Eigen::Vector3d& p,
                        double brightness) const {
    // Shell normal: away from the head centre, orthogonal to the tangent.
    Eigen::Vector3d n = p - head_center;
    n -= n.dot(t) * t;
    if (n.squaredNorm() < 1e-12) {
      n = Eigen::Vector3d::UnitZ() - t.z() * t;
      if (n.squaredNorm() < 1e-12) n = Eigen::Vector3d::UnitX();
    }
    n.normalize();
    const double tl = t.dot(light);
    const double sin_tl = std::sqrt(std::max(0.0, 1.0 - tl * tl));
    // Facing the light: 1 on the lit side of the shell, 0.35 on the far side, smooth in between.
    const double facing = std::clamp(0.5 + 0.5 * n.dot(light), 0.0, 1.0);
    const double shadow = 0.35 + 0.65 * facing;
    auto lobe = [&](double shift, double exponent) {
      const Eigen::Vector3d ts = (t + shift * n).normalized();
      const double th = ts.dot(half);
      return std::pow(std::max(0.0, 1.0 - th * th), 0.5 * exponent);
    };
    const double primary = spec > 0 ? spec * lobe(spec_shift, spec_exp) : 0.0;
    const double secondary = sec > 0 ? sec * lobe(sec_shift, sec_exp) : 0.0;
    const double body = ambient + diffuse * sin_tl * shadow + secondary * facing;
    const double white = primary * facing;
    Eigen::Vector3f c;
    for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(brightness * (base[i] * body + white));
    return c;
  }
};

// Projected pieces of all strands, in strand order (deterministic).
UninitializedArray<Piece> MakePieces(const RenderOptions& o, const HairModel& hair) {
  const ImageCamera camera(o.size);
  const double max_piece = o.max_piece_px;
  const int64_t n_strands = static_cast<int64_t>(hair.strands.size());
  // Segments are clipped to the picture grown by a margin no line can reach across.
  const double margin = 0.5 * o.hair_width_px * o.size / 1024.0 + 2.0;
  const double lo = -margin, hi = o.size + margin;
  // The part [t0, t1] of segment a → b whose projection lies in that square, and the number of
  // pieces it is cut into (0: nothing to draw: end-on, outside, NaN or infinite).
  struct Span {
    double t0 = 0, t1 = 0;
    int64_t pieces = 0;
  };
  auto span_of = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) -> Span {
    const Eigen::Vector2d pa = camera.PointToPixel(a.cast<double>());
    const Eigen::Vector2d d = camera.PointToPixel(b.cast<double>()) - pa;
    const double len_px = d.norm();
    if (!(len_px > 1e-4) || !std::isfinite(len_px)) return {};
    double t0 = 0, t1 = 1;
    for (int axis = 0; axis < 2; ++axis) {  // Liang–Barsky
      if (d[axis] == 0) {
        if (pa[axis] < lo || pa[axis] > hi) return {};
        continue;
      }
      double ta = (lo - pa[axis]) / d[axis], tb = (hi - pa[axis]) / d[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    const double clipped_px = (t1 - t0) * len_px;
    if (!(clipped_px > 1e-4)) return {};
    return {t0, t1, static_cast<int64_t>(std::ceil(clipped_px / max_piece))};
  };
  std::vector<int64_t> offsets(n_strands + 1, 0);
  ParallelFor(0, n_strands, [&](int64_t i) {
    const Strand& strand = hair.strands[i];
    int64_t count = 0;
    for (size_t k = 1; k < strand.size(); ++k) count += span_of(strand[k - 1], strand[k]).pieces;
    offsets[i + 1] = count;
  });
  for (int64_t i = 0; i < n_strands; ++i) offsets[i + 1] += offsets[i];
  CheckArgument(offsets.back() < (int64_t{1} << 32) - 1,
                "hair model too large to render: " + std::to_string(offsets.back()) + " pieces");
  UninitializedArray<Piece> pieces(offsets.back());
  const HairShading shading(o);
  ParallelFor(0, n_strands, [&](int64_t i) {
    const Strand& strand = hair.strands[i];
    if (strand.size() < 2) return;
    Rng rng = Rng::ForTask(o.strand_seed, static_cast<uint64_t>(i));
    const double jitter = std::max(0.2, 1.0 + o.strand_jitter * rng.Normal());
    const double length = StrandLength(strand);
    double arc = 0;
    Piece* out = pieces.data() + offsets[i];
    for (size_t k = 1; k < strand.size(); ++k) {
      const Eigen::Vector3d a = strand[k - 1].cast<double>();
      const Eigen::Vector3d b = strand[k].cast<double>();
      const double seg_len = (b - a).norm();
      const Span span = span_of(strand[k - 1], strand[k]);
      const int64_t count = span.pieces;
      if (count > 0) {
        const Eigen::Vector3d t = (b - a) / seg_len;
        for (int64_t j = 0; j < count; ++j) {
          const double f0 = span.t0 + (span.t1 - span.t0) * j / count;
          const double f1 = span.t0 + (span.t1 - span.t0) * (j + 1) / count;
          const Eigen::Vector3d p0 = a + f0 * (b - a);
          const Eigen::Vector3d p1 = a + f1 * (b - a);
          const double along = length > 0 ? (arc + 0.5 * (f0 + f1) * seg_len) / length : 1.0;
          const double root = 1.0 - o.root_darkening * std::max(0.0, 1.0 - along / o.root_fade);
          const Eigen::Vector3f c = shading.Shade(t, 0.5 * (p0 + p1), jitter * root);
          const Eigen::Vector2d uv0 = camera.PointToPixel(p0);
          const Eigen::Vector2d e = camera.PointToPixel(p1) - uv0;
          Piece& piece = *out++;
          piece.u0 = static_cast<float>(uv0.x());
          piece.v0 = static_cast<float>(uv0.y());
          piece.eu = static_cast<float>(e.x());
          piece.ev = static_cast<float>(e.y());
          piece.z0 = static_cast<float>(p0.z());
          piece.z1 = static_cast<float>(p1.z());
          for (int k = 0; k < 3; ++k) {
            piece.rgb[k] =
                static_cast<uint16_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * kColorScale));
          }
          piece.unused = 0;
        }
      }
      arc += seg_len;
    }
  });
  return pieces;
}

// Exact area of a unit pixel square covered by an infinite strip of half width h whose centre line
// lies at distance d from the pixel centre, for a line direction (cx, cy) (unit, absolute values).
// Projected on the strip normal, a uniform point of the square is the sum of two uniform variables
// of widths cx and cy (a trapezoid density); the coverage is the probability that it lies within
// the strip: F(d + h) − F(d − h) with F the trapezoid's distribution function.
struct StripCoverage {
  float a, b;   // widths of the two uniform variables, a ≥ b ≥ 0, a ≥ √2/2
  float h;      // half width of the strip
  float reach;  // coverage is 0 for d ≥ reach
  float inv_2ab;
  StripCoverage(float cx, float cy, float half_width) : h(half_width) {
    a = std::max(cx, cy);
    b = std::min(cx, cy);
    if (b < 1e-4f) b = 0;  // axis-aligned: a box
    reach = h + 0.5f * (a + b);
    inv_2ab = b > 0 ? 1.0f / (2 * a * b) : 0.0f;
  }
  // Distribution function of the projected offset, x measured from the centre.
  float Cdf(float x) const {
    const float t = x + 0.5f * (a + b);  // in [0, a + b]
    if (t <= 0) return 0;
    if (t >= a + b) return 1;
    if (b == 0) return t / a;
    if (t < b) return t * t * inv_2ab;
    if (t <= a) return (t - 0.5f * b) / a;
    const float r = a + b - t;
    return 1 - r * r * inv_2ab;
  }
  float operator()(float d) const { return Cdf(d + h) - Cdf(d - h); }
};

// Coarse map of the front-most visible hair depth: cells of `cell` × `cell` pixels, the maximum
// z of piece ends and midpoints falling in each cell (those hidden by the bust skipped), smoothed
// by a 3 × 3 average over the cells that hold hair. kNoDepth where a cell and its neighbours hold
// none.
struct FrontDepthGrid {
  int cell = 1, n = 0;   // cell size in px, cells per side
  std::vector<float> z;  // n × n, row-major

  // Front depth at the centre of pixel (x, y), bilinear between cell centres over the cells that
  // hold hair; kNoDepth when none of the four does.
  float At(int x, int y) const {
    const float gx = (x + 0.5f) / cell - 0.5f, gy = (y + 0.5f) / cell - 0.5f;
    const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
    const float fx = gx - ix, fy = gy - iy;
    float sum = 0, weight = 0;
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        const int cx = std::clamp(ix + dx, 0, n - 1), cy = std::clamp(iy + dy, 0, n - 1);
        const float value = z[static_cast<size_t>(cy) * n + cx];
        if (value == kNoDepth) continue;
        const float w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) + 1e-6f;
        sum += w * value;
        weight += w;
      }
    }
    return weight > 0 ? sum / weight : kNoDepth;
  }
};

FrontDepthGrid MakeFrontDepthGrid(const UninitializedArray<Piece>& pieces, int size,
                                  const BustLayer& bust, bool occlude, float bias) {
  FrontDepthGrid grid;
  grid.cell = std::max(1, static_cast<int>(std::lround(size / 128.0)));
  grid.n = (size + grid.cell - 1) / grid.cell;
  const size_t cells = static_cast<size_t>(grid.n) * grid.n;
  const int64_t n_pieces = static_cast<int64_t>(pieces.size());
  const int64_t n_chunks = std::clamp<int64_t>(n_pieces / 16384, 1, 16);
  std::vector<float> partial(cells * n_chunks, kNoDepth);
  ParallelFor(0, n_chunks, [&](int64_t c) {
    float* z = partial.data() + cells * c;
    for (int64_t i = n_pieces * c / n_chunks; i < n_pieces * (c + 1) / n_chunks; ++i) {
      const Piece& p = pieces[i];
      for (const float f : {0.0f, 0.5f, 1.0f}) {
        const float u = p.u0 + f * p.eu, v = p.v0 + f * p.ev;
        if (!(u >= 0 && v >= 0 && u < size && v < size)) continue;
        const int x = static_cast<int>(u), y = static_cast<int>(v);
        const float pz = p.z0 + f * (p.z1 - p.z0);
        if (occlude && bust.Seen(static_cast<size_t>(y) * size + x) &&
            pz < bust.z[static_cast<size_t>(y) * size + x] - bias) {
          continue;
        }
        float& cell = z[static_cast<size_t>(y / grid.cell) * grid.n + x / grid.cell];
        cell = std::max(cell, pz);
      }
    }
  });
  std::vector<float> merged(partial.begin(), partial.begin() + cells);
  for (int64_t c = 1; c < n_chunks; ++c) {
    for (size_t k = 0; k < cells; ++k) merged[k] = std::max(merged[k], partial[cells * c + k]);
  }
  grid.z.assign(cells, kNoDepth);
  for (int y = 0; y < grid.n; ++y) {
    for (int x = 0; x < grid.n; ++x) {
      float sum = 0;
      int count = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = x + dx, cy = y + dy;
          if (cx < 0 || cy < 0 || cx >= grid.n || cy >= grid.n) continue;
          const float value = merged[static_cast<size_t>(cy) * grid.n + cx];
          if (value == kNoDepth) continue;
          sum += value;
          ++count;
        }
      }
      if (count > 0) grid.z[static_cast<size_t>(y) * grid.n + x] = sum / count;
    }
  }
  return grid;
}

// Pixel bounds [x0, x1] × [y0, y1] (inclusive) a piece may touch; false when none in the image.
bool PieceBounds(const Piece& p, float reach, int size, int* x0, int* x1, int* y0, int* y1) {
  // Pixel x is touched when |x + 0.5 − u| < reach for some u of the piece.
  const float u1 = p.u0 + p.eu, v1 = p.v0 + p.ev;
  const float umin = std::min(p.u0, u1) - reach, umax = std::max(p.u0, u1) + reach;
  const float vmin = std::min(p.v0, v1) - reach, vmax = std::max(p.v0, v1) + reach;
  if (!(umax > 0.0f && vmax > 0.0f && umin < size && vmin < size)) return false;
  *x0 = std::max(0, static_cast<int>(std::floor(umin - 0.5f)));
  *x1 = std::min(size - 1, static_cast<int>(std::ceil(umax - 0.5f)));
  *y0 = std::max(0, static_cast<int>(std::floor(vmin - 0.5f)));
  *y1 = std::min(size - 1, static_cast<int>(std::ceil(vmax - 0.5f)));
  return *x0 <= *x1 && *y0 <= *y1;
}

}  // namespace

void RenderOptions::Check() const {
  CheckArgument(size >= 1 && size <= 32768,
                "RenderOptions.size = " + std::to_string(size) + " is outside [1, 32768]");
  CheckIn("hair_width_px", hair_width_px, 1e-6, 16, "(0, 16]");
  CheckIn("max_piece_px", max_piece_px, 1, 1e6, "[1, 1e6]");
  CheckColor("hair_color", hair_color);
  CheckIn("ambient", ambient, 0, 2, "[0, 2]");
  CheckIn("diffuse", diffuse, 0, 2, "[0, 2]");
  CheckIn("specular_strength", specular_strength, 0, 4, "[0, 4]");
  CheckIn("specular_exponent", specular_exponent, 1, 10000, "[1, 10000]");
  CheckIn("specular_shift", specular_shift, -1, 1, "[-1, 1]");
  CheckIn("secondary_strength", secondary_strength, 0, 4, "[0, 4]");
  CheckIn("secondary_exponent", secondary_exponent, 1, 10000, "[1, 10000]");
  CheckIn("secondary_shift", secondary_shift, -1, 1, "[-1, 1]");
  CheckIn("strand_jitter", strand_jitter, 0, 1, "[0, 1]");
  CheckIn("root_darkening", root_darkening, 0, 1, "[0, 1]");
  CheckIn("root_fade", root_fade, 1e-6, 1, "(0, 1]");
  CheckArgument(light_direction.allFinite() && light_direction.norm() > 1e-9,
                "RenderOptions.light_direction must be a finite non-zero vector");
  CheckArgument(head_center.allFinite(), "RenderOptions.head_center must be finite");
  CheckIn("depth_darkening", depth_darkening, 0, 1, "[0, 1]");
  CheckIn("depth_darkening_scale", depth_darkening_scale, 1e-6, 1, "(0, 1]");
  CheckIn("bust_depth_bias", bust_depth_bias, 0, 0.05, "[0, 0.05]");
  CheckColor("skin_color", skin_color);
  CheckIn("skin_ambient", skin_ambient, 0, 2, "[0, 2]");
  CheckColor("background", background);
}

float SrgbToLinear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float LinearToSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair,
                           const TriangleMesh* bust_mesh) {
  options.Check();
  const int s = options.size;
  const BustLayer bust = RasteriseBust(options, bust_mesh);
  const UninitializedArray<Piece> pieces = MakePieces(options, hair);

  // Line footprint: a strip of width w px (scaled from 1024) whose exact area coverage of each
  // pixel square is computed (StripCoverage), so a line's total opacity is w × its length at every
  // angle and sub-pixel offset.
  const float width = static_cast<float>(options.hair_width_px * s / 1024.0);
  const float half_width = 0.5f * width;
  // "Strong" fragments (used first for the direction map): the centre line passes within this of
  // the pixel centre; at least half a pixel so every line has strong pixels.
  const float strong_dist = std::max(half_width, 0.5f);
  const float reach = half_width + 0.7072f;  // a pixel square reaches ≤ √2/2 from its centre

  // Bin pieces into tiles: chunks of pieces count, then fill, so that it runs in parallel.
  const int tiles_x = (s + kTile - 1) / kTile;
  const int n_tiles = tiles_x * tiles_x;
  const int64_t n_pieces = static_cast<int64_t>(pieces.size());
  const int64_t n_chunks = std::clamp<int64_t>(n_pieces / 8192, 1, 64);
  auto chunk_begin = [&](int64_t c) { return n_pieces * c / n_chunks; };
  std::vector<uint32_t> counts(static_cast<size_t>(n_chunks) * n_tiles, 0);
  auto for_tiles = [&](const Piece& p, auto&& f) {
    int x0, x1, y0, y1;
    if (!PieceBounds(p, reach, s, &x0, &x1, &y0, &y1)) return;
    for (int ty = y0 / kTile; ty <= y1 / kTile; ++ty) {
      for (int tx = x0 / kTile; tx <= x1 / kTile; ++tx) f(ty * tiles_x + tx);
    }
  };
  ParallelFor(0, n_chunks, [&](int64_t c) {
    uint32_t* count = counts.data() + c * n_tiles;
    for (int64_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
      for_tiles(pieces[i], [&](int t) { ++count[t]; });
    }
  });
  std::vector<int64_t> tile_start(n_tiles + 1, 0);
  std::vector<int64_t> cursor(counts.size());
  {
    int64_t total = 0;
    for (int t = 0; t < n_tiles; ++t) {
      tile_start[t] = total;
      for (int64_t c = 0; c < n_chunks; ++c) {
        cursor[c * n_tiles + t] = total;
        total += counts[c * n_tiles + t];
      }
    }
    tile_start[n_tiles] = total;
  }
  UninitializedArray<uint32_t> binned(tile_start[n_tiles]);
  ParallelFor(0, n_chunks, [&](int64_t c) {
    int64_t* next = cursor.data() + c * n_tiles;
    for (int64_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
      for_tiles(pieces[i], [&](int t) { binned[next[t]++] = static_cast<uint32_t>(i); });
    }
  });

  RenderResult result;
  result.color = Image(s, s, 3);
  result.mask = Image(s, s, 1);
  result.direction = Image(s, s, 2);
  result.seen_orientation = Image(s, s, 2);
  result.depth = Image(s, s, 1);
  result.bust_mask = Image(s, s, 1);
  const float z_min = static_cast<float>(ModelBox::Origin().z());
  const float inv_depth = static_cast<float>(1.0 / ModelBox::Size().z());
  const float bias = static_cast<float>(options.bust_depth_bias);
  const bool occlude = options.bust_occludes;
  const Eigen::Vector3f background = ToLinear(options.background);
  const Eigen::Vector3f skin = ToLinear(options.skin_color);
  const Eigen::Vector3f light = options.light_direction.normalized().cast<float>();
  const float skin_ambient = static_cast<float>(options.skin_ambient);
  const bool darken = options.depth_darkening > 0 && !pieces.empty();
  const float darkening = static_cast<float>(options.depth_darkening);
  const float inv_darkening_scale = static_cast<float>(1.0 / options.depth_darkening_scale);
  const FrontDepthGrid front =
      darken ? MakeFrontDepthGrid(pieces, s, bust, occlude, bias) : FrontDepthGrid();

  ParallelFor(0, n_tiles, [&](int64_t tile) {
    const int tx0 = static_cast<int>(tile % tiles_x) * kTile;
    const int ty0 = static_cast<int>(tile / tiles_x) * kTile;
    const int tw = std::min(kTile, s - tx0), th = std::min(kTile, s - ty0);
    // Tile-local buffers, index (y − ty0)·kTile + (x − tx0).
    float color[kTile * kTile][3];
    float alpha[kTile * kTile];
    float bust_z[kTile * kTile];
    float strong_z[kTile * kTile], weak_z[kTile * kTile];
    float strong_dir[kTile * kTile][2], weak_dir[kTile * kTile][2];
    float seen[kTile * kTile][2];  // composited doubled-angle vector (cos 2θ, sin 2θ)
    for (int y = 0; y < th; ++y) {
      for (int x = 0; x < tw; ++x) {
        const int l = y * kTile + x;
        const size_t g = static_cast<size_t>(ty0 + y) * s + tx0 + x;
        Eigen::Vector3f c = background;
        if (options.draw_bust && bust.Seen(g)) {  // Lambert
          Eigen::Vector3f n(bust.normals[g * 3], bust.normals[g * 3 + 1], bust.normals[g * 3 + 2]);
          if (n.squaredNorm() > 0) n.normalize();
          c = skin * (skin_ambient + (1.0f - skin_ambient) * std::max(0.0f, n.dot(light)));
        }
        for (int k = 0; k < 3; ++k) color[l][k] = c[k];
        alpha[l] = 0;
        bust_z[l] = occlude && bust.Seen(g) ? bust.z[g] : kNoDepth;
        strong_z[l] = weak_z[l] = kNoDepth;
        seen[l][0] = seen[l][1] = 0.0f;
      }
    }
    // Back to front: sort by mean depth (ties by piece index, so the order is deterministic).
    std::vector<std::pair<float, uint32_t>> order;
    order.reserve(tile_start[tile + 1] - tile_start[tile]);
    for (int64_t k = tile_start[tile]; k < tile_start[tile + 1]; ++k) {
      const Piece& p = pieces[binned[k]];
      order.emplace_back(p.z0 + p.z1, binned[k]);
    }
    std::sort(order.begin(), order.end());
    for (const auto& entry : order) {
      const Piece& p = pieces[entry.second];
      int x0, x1, y0, y1;
      PieceBounds(p, reach, s, &x0, &x1, &y0, &y1);
      x0 = std::max(x0, tx0);
      x1 = std::min(x1, tx0 + tw - 1);
      y0 = std::max(y0, ty0);
      y1 = std::min(y1, ty0 + th - 1);
      const float ex = p.eu, ey = p.ev;
      const float len2 = ex * ex + ey * ey;
      const float inv_len2 = 1.0f / len2;
      const float inv_len = std::sqrt(inv_len2);
      const StripCoverage strip(std::abs(ex) * inv_len, std::abs(ey) * inv_len, half_width);
      // Unit growth direction in model axes (v grows downwards, y upwards).
      const float dx = ex * inv_len, dy = -ey * inv_len;
      const float c2 = dx * dx - dy * dy, s2 = 2 * dx * dy;  // doubled angle
      // Depth darkening, once per piece (the front-depth grid is coarser than a piece).
      float shade = 1.0f;
      if (darken) {
        const float mu = p.u0 + 0.5f * ex, mv = p.v0 + 0.5f * ey;
        const int mx = std::clamp(static_cast<int>(mu), 0, s - 1);
        const int my = std::clamp(static_cast<int>(mv), 0, s - 1);
        const float front_z = front.At(mx, my), mid_z = 0.5f * (p.z0 + p.z1);
        if (front_z > mid_z) {
          shade = 1.0f - darkening * (1.0f - std::exp((mid_z - front_z) * inv_darkening_scale));
        }
      }
      const float pr = shade * p.rgb[0] / kColorScale, pg = shade * p.rgb[1] / kColorScale,
                  pb = shade * p.rgb[2] / kColorScale;
      for (int y = y0; y <= y1; ++y) {
        const float cy = y + 0.5f - p.v0;
        for (int x = x0; x <= x1; ++x) {
          const float cx = x + 0.5f - p.u0;
          // Half-open pieces [0, 1): consecutive pieces of a strand do not overlap.
          const float t = (cx * ex + cy * ey) * inv_len2;
          if (t < 0.0f || t >= 1.0f) continue;
          const float dist = std::abs(cx * ey - cy * ex) * inv_len;
          if (dist >= strip.reach) continue;
          const float coverage = strip(dist);
          if (coverage <= 0.0f) continue;
          const int l = (y - ty0) * kTile + (x - tx0);
          const float z = p.z0 + t * (p.z1 - p.z0);
          if (z < bust_z[l] - bias) continue;  // behind the bust
          const float a = coverage;
          color[l][0] += a * (pr - color[l][0]);
          color[l][1] += a * (pg - color[l][1]);
          color[l][2] += a * (pb - color[l][2]);
          alpha[l] += a * (1.0f - alpha[l]);
          seen[l][0] += a * (c2 - seen[l][0]);
          seen[l][1] += a * (s2 - seen[l][1]);
          if (dist <= strong_dist) {
            if (z > strong_z[l]) {
              strong_z[l] = z;
              strong_dir[l][0] = dx;
              strong_dir[l][1] = dy;
            }
          } else if (z > weak_z[l]) {
            weak_z[l] = z;
            weak_dir[l][0] = dx;
            weak_dir[l][1] = dy;
          }
        }
      }
    }
    for (int y = 0; y < th; ++y) {
      for (int x = 0; x < tw; ++x) {
        const int l = y * kTile + x;
        const int u = tx0 + x, v = ty0 + y;
        for (int k = 0; k < 3; ++k) result.color.at(u, v, k) = LinearToSrgb(color[l][k]);
        result.mask.at(u, v) = alpha[l];
        result.seen_orientation.at(u, v, 0) = seen[l][0];
        result.seen_orientation.at(u, v, 1) = seen[l][1];
        const size_t g = static_cast<size_t>(v) * s + u;
        result.bust_mask.at(u, v) = options.draw_bust && bust.Seen(g) ? 1.0f : 0.0f;
        const bool strong = strong_z[l] != kNoDepth;
        if (strong || weak_z[l] != kNoDepth) {
          const float* d = strong ? strong_dir[l] : weak_dir[l];
          result.direction.at(u, v, 0) = d[0];
          result.direction.at(u, v, 1) = d[1];
          const float z = strong ? strong_z[l] : weak_z[l];
          result.depth.at(u, v) = std::clamp((z - z_min) * inv_depth, 0.0f, 1.0f);
        }
      }
    }
  });
  return result;
}

RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair) {
  return RenderStrands(options, hair, static_cast<const TriangleMesh*>(nullptr));
}

RenderResult RenderStrands(const RenderOptions& options, const HairModel& hair, const Bust* bust) {
  if (bust == nullptr) return RenderStrands(options, hair);
  const TriangleMesh mesh = bust->Mesh();
  return RenderStrands(options, hair, &mesh);
}

}  // namespace hairgan
