#include "hairgan/render/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render_test_util.h"

namespace hairgan {
namespace {

using render_testing::StraightStrand;

constexpr double kDeg = M_PI / 180.0;

// Distance in pixels from pixel (u, v)'s centre to the segment a–b (pixel coordinates).
double PixelToSegment(int u, int v, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d c(u + 0.5, v + 0.5);
  const Eigen::Vector2d e = b - a;
  const double t = std::clamp((c - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + t * e - c).norm();
}

// Options for crisp geometric checks: 1 px wide lines at size s, no jitter.
RenderOptions LineOptions(int s) {
  RenderOptions o;
  o.size = s;
  o.hair_width_px = 1024.0 / s;  // 1 px at this size
  o.strand_jitter = 0;
  return o;
}

// Writes a preview PNG when HAIRGAN_RENDER_PREVIEW_DIR is set (for looking at the renders).
void MaybeWritePreview(const std::string& name, const Image& image) {
  if (const char* dir = std::getenv("HAIRGAN_RENDER_PREVIEW_DIR")) {
    WritePng(std::string(dir) + "/" + name + ".png", image);
  }
}

TEST(RenderStrands, StraightStrandAtManyAnglesLiesOnTheLineWithTheRightDirection) {
  const int s = 256;
  const RenderOptions o = LineOptions(s);
  const ImageCamera camera(s);
  const Eigen::Vector3d c(0.013, 1.60, 0.0);
  for (const double angle_deg : {0.0, 17.0, 45.0, 90.0, 133.0, 200.0, 271.0, 333.3}) {
    SCOPED_TRACE("angle " + std::to_string(angle_deg));
    const Eigen::Vector3d d(std::cos(angle_deg * kDeg), std::sin(angle_deg * kDeg), 0.0);
    const Eigen::Vector3d root = c - 0.15 * d, tip = c + 0.15 * d;
    HairModel hair;
    hair.strands.push_back(StraightStrand(root, tip, 40));
    const RenderResult r = RenderStrands(o, hair);
    ASSERT_EQ(r.mask.width, s);
    ASSERT_EQ(r.direction.channels, 2);
    const Eigen::Vector2d a = camera.PointToPixel(root), b = camera.PointToPixel(tip);
    double total = 0;
    int far_pixels = 0, bad_direction = 0, bad_seen = 0, hair_pixels = 0;
    for (int v = 0; v < s; ++v) {
      for (int u = 0; u < s; ++u) {
        const float m = r.mask.at(u, v);
        const float dx = r.direction.at(u, v, 0), dy = r.direction.at(u, v, 1);
        if (m <= 0) {
          EXPECT_EQ(dx, 0.0f);
          EXPECT_EQ(dy, 0.0f);
          continue;
        }
        ++hair_pixels;
        total += m;
        // A 1 px wide strip touches only pixels whose square it overlaps: centre within
        // 0.5 + √2/2 px of the centre line (less for most angles).
        if (PixelToSegment(u, v, a, b) > 0.5 + std::sqrt(0.5) + 1e-4) ++far_pixels;
        const double err = std::acos(std::clamp(dx * d.x() + dy * d.y(), -1.0, 1.0)) / kDeg;
        if (err > 1.0 || std::abs(std::hypot(dx, dy) - 1.0) > 1e-5) ++bad_direction;
        // One strand: the seen orientation is its doubled angle scaled by the coverage.
        const float c2 = r.seen_orientation.at(u, v, 0), s2 = r.seen_orientation.at(u, v, 1);
        const double doubled = std::remainder(std::atan2(s2, c2) - 2 * angle_deg * kDeg, 2 * M_PI);
        if (std::abs(doubled) > 2 * kDeg || std::abs(std::hypot(c2, s2) - m) > 1e-5) ++bad_seen;
      }
    }
    EXPECT_EQ(far_pixels, 0);
    EXPECT_EQ(bad_direction, 0);
    EXPECT_EQ(bad_seen, 0);
    // Exact area coverage integrates to width × length (1 px × segment length in px), up to the
    // ends (pieces are cut square at pixel centres).
    const double length_px = (b - a).norm();
    EXPECT_NEAR(total, length_px, 0.015 * length_px);
    EXPECT_GT(hair_pixels, length_px);
    // Along the line (away from the ends) some pixel of every 3 × 3 neighbourhood is at least half
    // covered: no gaps.
    for (double f = 0.05; f <= 0.95; f += 0.01) {
      const Eigen::Vector2d q = a + f * (b - a);
      float best = 0;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          best =
              std::max(best, r.mask.at(static_cast<int>(q.x()) + du, static_cast<int>(q.y()) + dv));
        }
      }
      EXPECT_GE(best, 0.5f) << "gap at f = " << f;
    }
  }
}

TEST(RenderStrands, GrowthDirectionPointsFromRootToTipWithYUp) {
  const RenderOptions o = LineOptions(128);
  const ImageCamera camera(128);
  HairModel up, down;
  up.strands.push_back(StraightStrand({0, 1.5, 0}, {0, 1.7, 0}, 10));    // grows upwards
  down.strands.push_back(StraightStrand({0, 1.7, 0}, {0, 1.5, 0}, 10));  // grows downwards
  const Eigen::Vector2d mid = camera.PointToPixel({0, 1.6, 0});
  const int u = static_cast<int>(mid.x()), v = static_cast<int>(mid.y());
  const RenderResult ru = RenderStrands(o, up), rd = RenderStrands(o, down);
  ASSERT_GT(ru.mask.at(u, v), 0.0f);
  EXPECT_NEAR(ru.direction.at(u, v, 0), 0.0f, 1e-6);
  EXPECT_NEAR(ru.direction.at(u, v, 1), 1.0f, 1e-6);
  EXPECT_NEAR(rd.direction.at(u, v, 1), -1.0f, 1e-6);
  // Sideways: root at the left of the picture, tip at the right → +x.
  HairModel right;
  right.strands.push_back(StraightStrand({-0.1, 1.6, 0}, {0.1, 1.6, 0}, 10));
  const RenderResult rr = RenderStrands(o, right);
  const Eigen::Vector2d p = camera.PointToPixel({0.0, 1.6, 0});
  EXPECT_NEAR(rr.direction.at(static_cast<int>(p.x()), static_cast<int>(p.y()), 0), 1.0f, 1e-6);
}

// Two crossing strands: the nearer one (larger z) wins the direction, depth, colour and the seen
// orientation.
TEST(RenderStrands, DepthTestFrontStrandHidesTheOneBehind) {
  const int s = 128;
  const RenderOptions o = LineOptions(s);
  const ImageCamera camera(s);
  // Put both strands through pixel centres so the front one covers the crossing pixel fully.
  const int u = 64, v = 70;
  const Eigen::Vector2d xy = camera.PixelCenter(u, v);
  auto horizontal = [&](double z) {
    return StraightStrand({xy.x() - 0.1, xy.y(), z}, {xy.x() + 0.1, xy.y(), z}, 20);
  };
  auto vertical = [&](double z) {
    return StraightStrand({xy.x(), xy.y() + 0.1, z}, {xy.x(), xy.y() - 0.1, z}, 20);  // grows down
  };
  for (const bool horizontal_in_front : {true, false}) {
    for (const bool front_first_in_list : {true, false}) {
      SCOPED_TRACE(std::string(horizontal_in_front ? "horizontal" : "vertical") + " in front, " +
                   (front_first_in_list ? "listed first" : "listed last"));
      const double z_h = horizontal_in_front ? 0.05 : -0.05;
      const double z_v = -z_h;
      HairModel both, front_only;
      Strand h = horizontal(z_h), w = vertical(z_v);
      const Strand& front = horizontal_in_front ? h : w;
      const Strand& back = horizontal_in_front ? w : h;
      both.strands =
          front_first_in_list ? std::vector<Strand>{front, back} : std::vector<Strand>{back, front};
      front_only.strands = {front};
      const RenderResult r = RenderStrands(o, both);
      const RenderResult f = RenderStrands(o, front_only);
      EXPECT_NEAR(r.mask.at(u, v), 1.0f, 1e-6);
      // The front strand covers the crossing pixel: it is all that is seen there, (cos 2θ, sin 2θ)
      // = (1, 0) for the horizontal strand and (−1, 0) for the vertical one.
      EXPECT_NEAR(r.seen_orientation.at(u, v, 0), horizontal_in_front ? 1.0f : -1.0f, 1e-4);
      EXPECT_NEAR(r.seen_orientation.at(u, v, 1), 0.0f, 1e-4);
      if (horizontal_in_front) {
        EXPECT_NEAR(r.direction.at(u, v, 0), 1.0f, 1e-6);
        EXPECT_NEAR(r.direction.at(u, v, 1), 0.0f, 1e-6);
      } else {
        EXPECT_NEAR(r.direction.at(u, v, 0), 0.0f, 1e-6);
        EXPECT_NEAR(r.direction.at(u, v, 1), -1.0f, 1e-6);
      }
      const double expected_depth = (0.05 - ModelBox::Origin().z()) / ModelBox::Size().z();
      EXPECT_NEAR(r.depth.at(u, v), expected_depth, 1e-5);
      // (float strand coordinates put the line up to ~1e-4 px off the pixel centre)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.color.at(u, v, k), f.color.at(u, v, k), 2e-3);
    }
  }
}

// A flat square "bust" (two triangles facing the camera) at z = 0.05 covering the image centre.
TriangleMesh SquareMesh(double half, double z) {
  TriangleMesh m;
  const Eigen::Vector3d c = ModelBox::Center();
  m.vertices = {Eigen::Vector3f(c.x() - half, c.y() - half, z),
                Eigen::Vector3f(c.x() + half, c.y() - half, z),
                Eigen::Vector3f(c.x() + half, c.y() + half, z),
                Eigen::Vector3f(c.x() - half, c.y() + half, z)};
  m.faces = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  return m;
}

TEST(RenderStrands, StrandBehindTheBustIsHidden) {
  const int s = 128;
  RenderOptions o = LineOptions(s);
  const ImageCamera camera(s);
  const TriangleMesh square = SquareMesh(0.1, 0.05);
  const Eigen::Vector3d c = ModelBox::Center();
  for (const double z : {0.0, 0.1}) {
    SCOPED_TRACE("strand z = " + std::to_string(z));
    HairModel hair;  // a horizontal strand crossing the whole square and beyond it
    hair.strands.push_back(StraightStrand({c.x() - 0.3, c.y(), z}, {c.x() + 0.3, c.y(), z}, 30));
    const RenderResult r = RenderStrands(o, hair, &square);
    const Eigen::Vector2d inside = camera.PointToPixel({c.x(), c.y(), 0});
    const Eigen::Vector2d outside = camera.PointToPixel({c.x() + 0.2, c.y(), 0});
    const int vi = static_cast<int>(inside.y());
    float inside_mask = 0, outside_mask = 0;
    for (int dv = -1; dv <= 1; ++dv) {
      inside_mask = std::max(inside_mask, r.mask.at(static_cast<int>(inside.x()), vi + dv));
      outside_mask = std::max(outside_mask, r.mask.at(static_cast<int>(outside.x()), vi + dv));
    }
    EXPECT_GT(outside_mask, 0.5f);
    EXPECT_EQ(r.bust_mask.at(static_cast<int>(inside.x()), vi), 1.0f);
    EXPECT_EQ(r.bust_mask.at(static_cast<int>(outside.x()), vi), 0.0f);
    if (z < 0.05) {
      EXPECT_EQ(inside_mask, 0.0f);
      // Hidden hair leaves no trace anywhere over the square.
      const Eigen::Vector2d lo = camera.PointToPixel({c.x() - 0.09, c.y() + 0.09, 0});
      const Eigen::Vector2d hi = camera.PointToPixel({c.x() + 0.09, c.y() - 0.09, 0});
      for (int v = static_cast<int>(lo.y()); v <= static_cast<int>(hi.y()); ++v) {
        for (int u = static_cast<int>(lo.x()); u <= static_cast<int>(hi.x()); ++u) {
          ASSERT_EQ(r.mask.at(u, v), 0.0f) << u << "," << v;
          ASSERT_EQ(r.direction.at(u, v, 0), 0.0f);
        }
      }
    } else {
      EXPECT_GT(inside_mask, 0.5f);
    }
  }
  // The bust is shaded: a square facing the camera, lit from the front, is brighter than ambient
  // alone and has the skin hue (red > green > blue).
  HairModel none;
  const RenderResult r = RenderStrands(o, none, &square);
  const Eigen::Vector2d centre = camera.PointToPixel(c);
  const int u = static_cast<int>(centre.x()), v = static_cast<int>(centre.y());
  EXPECT_GT(r.color.at(u, v, 0), r.color.at(u, v, 1));
  EXPECT_GT(r.color.at(u, v, 1), r.color.at(u, v, 2));
  EXPECT_NEAR(r.color.at(0, 0, 0), o.background.x(), 1e-3);  // background elsewhere
  o.draw_bust = false;
  const RenderResult hidden = RenderStrands(o, none, &square);
  EXPECT_NEAR(hidden.color.at(u, v, 0), o.background.x(), 1e-3);
  EXPECT_EQ(hidden.bust_mask.at(u, v), 0.0f);
}

TEST(RenderStrands, ThinLinesAtSmallSizesAreFainterNotWider) {
  // hair_width_px = 1 is 1 px at S = 1024 and 0.5 px at S = 512: peak opacity 0.5, same reach.
  RenderOptions o;
  o.size = 512;
  const ImageCamera camera(o.size);
  HairModel hair;
  const Eigen::Vector2d xy = camera.PixelCenter(200, 300);
  hair.strands.push_back(StraightStrand({xy.x() - 0.1, xy.y(), 0}, {xy.x() + 0.1, xy.y(), 0}, 20));
  const RenderResult r = RenderStrands(o, hair);
  // (float strand coordinates put the line up to ~1e-4 px off the pixel centre)
  EXPECT_NEAR(r.mask.at(200, 300), 0.5f, 1e-3);
  EXPECT_LT(r.mask.at(200, 299), 1e-3f);
  EXPECT_LT(r.mask.at(200, 301), 1e-3f);
  double total = 0;
  for (float m : r.mask.pixels) total += m;
  const double length_px = 0.2 / camera.pixel_size();
  EXPECT_NEAR(total, 0.5 * length_px, 0.03 * length_px);
}

TEST(RenderStrands, ColourStaysInTheUnitRangeEvenWithExtremeOptions) {
  RenderOptions o;
  o.size = 128;
  o.hair_color = {1, 1, 1};
  o.ambient = 2;
  o.diffuse = 2;
  o.specular_strength = 4;
  o.secondary_strength = 4;
  o.hair_width_px = 16;
  const HairModel hair = render_testing::StrandFan(200, 30, 5);
  const RenderResult r = RenderStrands(o, hair);
  const TriangleMesh square = SquareMesh(0.15, 0.0);
  const RenderResult rb = RenderStrands(o, hair, &square);
  for (const RenderResult* x : {&r, &rb}) {
    for (float c : x->color.pixels) {
      ASSERT_GE(c, 0.0f);
      ASSERT_LE(c, 1.0f);
    }
    for (float m : x->mask.pixels) {
      ASSERT_GE(m, 0.0f);
      ASSERT_LE(m, 1.0f);
    }
  }
}

TEST(RenderStrands, SameImagesForAnyThreadCount) {
  const HairModel hair = render_testing::SyntheticHairdo(1500, 40, 3);
  RenderOptions o;
  o.size = 200;  // not a multiple of the tile size
  const TriangleMesh square = SquareMesh(0.08, 0.0);
  const int saved = ThreadCount();
  SetThreadCount(1);
  const RenderResult one = RenderStrands(o, hair, &square);
  SetThreadCount(3);
  const RenderResult three = RenderStrands(o, hair, &square);
  SetThreadCount(saved);
  EXPECT_EQ(one.color.pixels, three.color.pixels);
  EXPECT_EQ(one.mask.pixels, three.mask.pixels);
  EXPECT_EQ(one.direction.pixels, three.direction.pixels);
  EXPECT_EQ(one.depth.pixels, three.depth.pixels);
}

TEST(RenderStrands, DegenerateInputsRenderNothing) {
  RenderOptions o;
  o.size = 64;
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0)});                     // 1 point
  hair.strands.push_back(StraightStrand({0, 1.6, -0.1}, {0, 1.6, 0.1}, 5));  // end-on
  hair.strands.push_back(StraightStrand({5, 1.6, 0}, {6, 1.6, 0}, 5));       // off-image
  hair.strands.push_back({});                                                // empty
  const float inf = std::numeric_limits<float>::infinity();
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0), Eigen::Vector3f(inf, 1.6f, 0)});  // ∞
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0), Eigen::Vector3f(NAN, 1.6f, 0)});  // NaN
  const RenderResult r = RenderStrands(o, hair);
  for (float m : r.mask.pixels) ASSERT_EQ(m, 0.0f);
  for (float d : r.direction.pixels) ASSERT_EQ(d, 0.0f);
  // A strand from inside the picture to 1e30 m away is drawn (clipped), without blowing up.
  HairModel far;
  far.strands.push_back({Eigen::Vector3f(0, 1.6f, 0), Eigen::Vector3f(1e30f, 1.6f, 0)});
  const RenderResult f = RenderStrands(o, far);
  double total = 0;
  for (float m : f.mask.pixels) total += m;
  const ImageCamera camera(o.size);
  const double visible_px = o.size - camera.PointToPixel({0, 1.6, 0}).x();
  const double width_px = o.hair_width_px * o.size / 1024.0;
  EXPECT_NEAR(total, width_px * visible_px, 0.05 * width_px * visible_px);
}

TEST(RenderOptions, CheckNamesTheBadField) {
  RenderOptions o;
  o.size = 0;
  try {
    o.Check();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos);
  }
  o = RenderOptions();
  o.hair_color = {0.5f, 1.5f, 0.5f};
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = RenderOptions();
  o.light_direction = Eigen::Vector3d::Zero();
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = RenderOptions();
  o.specular_exponent = 0.5;
  try {
    RenderStrands(o, HairModel());
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("specular_exponent"), std::string::npos);
  }
}

TEST(RandomRenderOptions, DeterministicForASeedAndValid) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 50; ++i) {
    const RenderOptions x = RandomRenderOptions(a), y = RandomRenderOptions(b);
    const RenderOptions z = RandomRenderOptions(c);
    x.Check();
    z.Check();
    EXPECT_EQ(x.hair_color, y.hair_color);
    EXPECT_EQ(x.light_direction, y.light_direction);
    EXPECT_EQ(x.specular_strength, y.specular_strength);
    EXPECT_EQ(x.background, y.background);
    EXPECT_EQ(x.strand_seed, y.strand_seed);
    EXPECT_NE(x.light_direction, z.light_direction);
    EXPECT_GT(x.light_direction.z(), 0.0);  // lit from the camera side
  }
  // Geometry comes from the base options.
  RenderOptions base;
  base.size = 321;
  base.hair_width_px = 2.5;
  Rng d(1);
  const RenderOptions r = RandomRenderOptions(d, base);
  EXPECT_EQ(r.size, 321);
  EXPECT_EQ(r.hair_width_px, 2.5);
}

TEST(RandomRenderOptions, HairShadesFollowTheirFrequencies) {
  Rng rng(7);
  const int n = 40000;
  int counts[7] = {};
  for (int i = 0; i < n; ++i) ++counts[static_cast<int>(RandomHairShade(rng))];
  const double expected[7] = {0.30, 0.25, 0.16, 0.09, 0.08, 0.05, 0.07};
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(counts[k] / double(n), expected[k], 0.01)
        << HairShadeName(static_cast<HairShade>(k));
  }
  // Blond is brighter than black, red is redder than it is green.
  Rng r2(9);
  const Eigen::Vector3f blond = RandomHairColor(HairShade::kBlond, r2);
  const Eigen::Vector3f black = RandomHairColor(HairShade::kBlack, r2);
  const Eigen::Vector3f red = RandomHairColor(HairShade::kRed, r2);
  EXPECT_GT(blond.sum(), 4 * black.sum());
  EXPECT_GT(red.x(), 1.8f * red.y());
}

TEST(Srgb, RoundTripAndKnownValues) {
  EXPECT_NEAR(SrgbToLinear(0.5f), 0.21404f, 1e-4);
  EXPECT_NEAR(LinearToSrgb(0.21404f), 0.5f, 1e-4);
  for (float c = 0; c <= 1.0f; c += 0.01f) EXPECT_NEAR(LinearToSrgb(SrgbToLinear(c)), c, 1e-5);
}

// Renders synthetic strand sets; with HAIRGAN_RENDER_PREVIEW_DIR set, writes them for a look.
TEST(RenderStrands, SyntheticHairdoCoversItsSilhouette) {
  const HairModel hair = render_testing::SyntheticHairdo(4000, 60, 11);
  RenderOptions o;
  o.size = 512;
  const RenderResult r = RenderStrands(o, hair);
  // The hairdo's top (above the head centre, on the centre line) is densely covered.
  const ImageCamera camera(o.size);
  const Eigen::Vector2d top = camera.PointToPixel({0.0, 1.80, 0.0});
  EXPECT_GT(r.mask.at(static_cast<int>(top.x()), static_cast<int>(top.y())), 0.9f);
  // Below the head centre all hair falls: the growth direction points down (dy < 0).
  const int centre_row = static_cast<int>(camera.PointToPixel({0.0, 1.72, 0.0}).y());
  int below = 0, falling = 0;
  for (int v = centre_row + 1; v < o.size; ++v) {
    for (int u = 0; u < o.size; ++u) {
      if (r.mask.at(u, v) == 0) continue;
      ++below;
      if (r.direction.at(u, v, 1) < 0) ++falling;
    }
  }
  EXPECT_GT(below, 5000);
  EXPECT_GT(falling, 0.95 * below);
  MaybeWritePreview("hairdo_color", r.color);
  MaybeWritePreview("hairdo_mask", r.mask);
  Image dir(o.size, o.size, 3);
  for (int v = 0; v < o.size; ++v) {
    for (int u = 0; u < o.size; ++u) {
      if (r.mask.at(u, v) == 0) continue;
      dir.at(u, v, 0) = 0.5f * (1 + r.direction.at(u, v, 0));
      dir.at(u, v, 1) = 0.5f * (1 + r.direction.at(u, v, 1));
      dir.at(u, v, 2) = r.depth.at(u, v);
    }
  }
  MaybeWritePreview("hairdo_direction", dir);
  if (std::getenv("HAIRGAN_RENDER_PREVIEW_DIR") != nullptr) {
    // A fan of strands, for a look only.
    const RenderResult rf = RenderStrands(o, render_testing::StrandFan(300, 60, 12));
    MaybeWritePreview("fan_color", rf.color);
    std::vector<Image> sheet = {r.color, dir, rf.color};
    for (int i = 0; i < 5; ++i) {
      Rng rng = Rng::ForTask(100, i);
      sheet.push_back(RenderStrands(RandomRenderOptions(rng, o), hair).color);
    }
    ContactSheetOptions co;
    co.columns = 4;
    MaybeWritePreview("hairdo_sheet", TileImages(sheet, co));
    WriteHairModel(std::string(std::getenv("HAIRGAN_RENDER_PREVIEW_DIR")) + "/hairdo.data", hair);
    // A 200 × 200 crop of a 1024 render at the fringe, to look at the line quality.
    RenderOptions big = o;
    big.size = 1024;
    const RenderResult b = RenderStrands(big, hair);
    Image crop(200, 200, 3);
    for (int v = 0; v < 200; ++v) {
      for (int u = 0; u < 200; ++u) {
        for (int k = 0; k < 3; ++k) crop.at(u, v, k) = b.color.at(600 + u, 560 + v, k);
      }
    }
    MaybeWritePreview("hairdo_1024_crop", crop);
  }
}

}  // namespace
}  // namespace hairgan
