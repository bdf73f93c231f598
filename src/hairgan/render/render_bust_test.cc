// Render tests that need the bust layer's implementation (Bust::Procedural).
#include <gtest/gtest.h>

#include <cstdlib>

#include "hairgan/bust/bust.h"
#include "hairgan/core/model_space.h"
#include "hairgan/io/png.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render.h"
#include "hairgan/render/render_test_util.h"
#include "hairgan/render/views.h"

namespace hairgan {
namespace {

using render_testing::StraightStrand;

TEST(RenderWithBust, StrandBehindTheHeadIsHiddenWhereTheHeadIs) {
  const Bust bust = Bust::Procedural();
  RenderOptions o;
  o.size = 256;
  o.hair_width_px = 4;  // 1 px at 256
  const ImageCamera camera(o.size);
  HairModel hair;  // horizontal, at eye height, 20 cm behind the head centre
  hair.strands.push_back(StraightStrand({-0.3, 1.72, -0.2}, {0.3, 1.72, -0.2}, 60));
  const RenderResult r = RenderStrands(o, hair, &bust);
  const int v = static_cast<int>(camera.PointToPixel({0, 1.72, 0}).y());
  auto best = [&](double x) {
    const int u = static_cast<int>(camera.PointToPixel({x, 1.72, 0}).x());
    float m = 0;
    for (int dv = -1; dv <= 1; ++dv) m = std::max(m, r.mask.at(u, v + dv));
    return m;
  };
  const int u_centre = static_cast<int>(camera.PointToPixel({0, 1.72, 0}).x());
  EXPECT_EQ(r.bust_mask.at(u_centre, v), 1.0f);  // the face is there
  EXPECT_EQ(best(0.0), 0.0f);                    // hidden behind it
  EXPECT_EQ(best(0.05), 0.0f);
  EXPECT_GT(best(0.25), 0.45f);  // beside the head: seen
  EXPECT_GT(best(-0.25), 0.45f);
  // In front of the face the same strand is seen everywhere.
  HairModel front;
  front.strands.push_back(StraightStrand({-0.3, 1.72, 0.2}, {0.3, 1.72, 0.2}, 60));
  const RenderResult f = RenderStrands(o, front, &bust);
  const int u = static_cast<int>(camera.PointToPixel({0.0, 1.72, 0}).x());
  float m = 0;
  for (int dv = -1; dv <= 1; ++dv) m = std::max(m, f.mask.at(u, v + dv));
  EXPECT_GT(m, 0.45f);
}

// A bob-like hairdo grown from the bust's scalp: strands leave along the normal, bend down under
// "gravity" and are kept 2 mm outside the bust.
HairModel HairdoOnBust(const Bust& bust, int count, int points, uint64_t seed) {
  HairModel hair;
  Rng rng(seed);
  for (const ScalpPoint& root : bust.SampleScalp(count, seed)) {
    const double length = rng.Uniform(0.12, 0.30);
    const double step = length / (points - 1);
    Eigen::Vector3d p = root.position + 0.002 * root.normal, d = root.normal;
    Strand s(points);
    for (int k = 0; k < points; ++k) {
      s[k] = p.cast<float>();
      d = (d + Eigen::Vector3d(0, -0.12, 0)).normalized();
      p = bust.PushOutside(p + step * d, 0.002);
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

// With HAIRGAN_RENDER_PREVIEW_DIR set, writes a 4-view sheet of a synthetic hairdo on the bust.
TEST(RenderWithBust, FourViewsOfAHairdoOnTheBust) {
  const Bust bust = Bust::Procedural();
  const HairModel hair = HairdoOnBust(bust, 3000, 50, 21);
  RenderOptions o;
  o.size = 256;
  const std::vector<View> views = {View::kFront, View::kLeft, View::kBack, View::kRight};
  const std::vector<RenderResult> r = RenderViews(o, hair, &bust, views);
  ASSERT_EQ(r.size(), 4u);
  const ImageCamera camera(o.size);
  // The face centre is bust in the front view; in the back view the same pixel shows the back of
  // the head, covered by hair; every view shows both hair and bust.
  const Eigen::Vector2d face = camera.PointToPixel({0, 1.70, 0});
  const int u = static_cast<int>(face.x()), v = static_cast<int>(face.y());
  EXPECT_EQ(r[0].bust_mask.at(u, v), 1.0f);
  EXPECT_GT(r[2].mask.at(u, v), 0.9f);
  for (const RenderResult& x : r) {
    double hair_area = 0, bust_area = 0;
    for (float m : x.mask.pixels) hair_area += m;
    for (float b : x.bust_mask.pixels) bust_area += b;
    EXPECT_GT(hair_area, 0.02 * o.size * o.size);
    EXPECT_GT(bust_area, 0.05 * o.size * o.size);
  }
  if (const char* dir = std::getenv("HAIRGAN_RENDER_PREVIEW_DIR")) {
    std::vector<Image> pictures;
    for (const RenderResult& x : r) pictures.push_back(x.color);
    WritePng(std::string(dir) + "/bust_views.png", TileImages(pictures));
  }
}

}  // namespace
}  // namespace hairgan
