#include "hairgan/render/views.h"

#include <gtest/gtest.h>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/render/render_test_util.h"

namespace hairgan {
namespace {

TEST(Views, NamesRoundTripAndListsParse) {
  for (const View v : {View::kFront, View::kLeft, View::kBack, View::kRight}) {
    EXPECT_EQ(ParseView(ViewName(v)), v);
  }
  const std::vector<View> views = ParseViews("front,left,back,right");
  EXPECT_EQ(views, (std::vector<View>{View::kFront, View::kLeft, View::kBack, View::kRight}));
  EXPECT_EQ(ParseViews("back"), std::vector<View>{View::kBack});
  EXPECT_THROW(ParseViews(""), InvalidArgument);
  EXPECT_THROW(ParseViews("front,top"), InvalidArgument);
  try {
    ParseView("Front");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("Front"), std::string::npos);
  }
}

TEST(Views, RotationsShowTheNamedSide) {
  const Eigen::Vector3d c = ModelBox::Center();
  const Eigen::Vector3d nose = c + Eigen::Vector3d(0, 0, 0.13);      // in front of the axis
  const Eigen::Vector3d left_ear = c + Eigen::Vector3d(0.08, 0, 0);  // subject's left is +x
  const Eigen::Vector3d right_ear = c - Eigen::Vector3d(0.08, 0, 0);
  // Front: identity.
  EXPECT_TRUE(ViewTransform(View::kFront).isApprox(Eigen::Isometry3d::Identity()));
  // Left: the left ear faces the camera (+z), the nose points to the picture's left (−x).
  const Eigen::Isometry3d left = ViewTransform(View::kLeft);
  EXPECT_TRUE((left * left_ear).isApprox(c + Eigen::Vector3d(0, 0, 0.08), 1e-12));
  EXPECT_TRUE((left * nose).isApprox(c + Eigen::Vector3d(-0.13, 0, 0), 1e-12));
  // Right: the right ear faces the camera, the nose points right.
  const Eigen::Isometry3d right = ViewTransform(View::kRight);
  EXPECT_TRUE((right * right_ear).isApprox(c + Eigen::Vector3d(0, 0, 0.08), 1e-12));
  EXPECT_TRUE((right * nose).isApprox(c + Eigen::Vector3d(0.13, 0, 0), 1e-12));
  // Back: the nose goes behind, x mirrored; heights never change.
  const Eigen::Isometry3d back = ViewTransform(View::kBack);
  EXPECT_TRUE((back * nose).isApprox(c + Eigen::Vector3d(0, 0, -0.13), 1e-12));
  EXPECT_TRUE((back * left_ear).isApprox(right_ear, 1e-12));
  const Eigen::Vector3d p(0.1, 1.5, -0.2);
  for (const View v : {View::kLeft, View::kBack, View::kRight}) {
    EXPECT_NEAR((ViewTransform(v) * p).y(), 1.5, 1e-12);
    // The axis through the box centre is fixed.
    EXPECT_TRUE((ViewTransform(v) * Eigen::Vector3d(c.x(), 1.3, c.z()))
                    .isApprox(Eigen::Vector3d(c.x(), 1.3, c.z()), 1e-12));
  }
  EXPECT_NEAR(ViewYawDegrees(View::kLeft), -90, 0);
}

TEST(Views, TransformHairKeepsStrandsAndOrder) {
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0.1f, 1.6f, 0.05f), Eigen::Vector3f(0.1f, 1.5f, 0.06f)});
  hair.strands.push_back({Eigen::Vector3f(0.0f, 1.7f, 0.0f)});  // 1-point strand stays
  const Eigen::Isometry3d t = ViewTransform(View::kBack);
  const HairModel turned = TransformHair(hair, t);
  ASSERT_EQ(turned.strands.size(), 2u);
  ASSERT_EQ(turned.strands[0].size(), 2u);
  ASSERT_EQ(turned.strands[1].size(), 1u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(
        turned.strands[0][k].cast<double>().isApprox(t * hair.strands[0][k].cast<double>(), 1e-6));
  }
  EXPECT_NEAR(StrandLength(turned.strands[0]), StrandLength(hair.strands[0]), 1e-6);
}

// A vertical strand on the subject's left (+x) and a small card in front of the face: each view
// shows them where its rotation says.
TEST(RenderViews, EachViewShowsTheNamedSide) {
  const Eigen::Vector3d c = ModelBox::Center();
  HairModel hair;
  hair.strands.push_back(
      render_testing::StraightStrand({c.x() + 0.1, 1.7, c.z()}, {c.x() + 0.1, 1.5, c.z()}, 20));
  // A 4 cm square card facing the camera, 0.1 m in front of the axis, centred at y = 1.6.
  TriangleMesh card;
  const float h = 0.02f, y = 1.6f, z = static_cast<float>(c.z() + 0.1);
  const float x = static_cast<float>(c.x());
  card.vertices = {{x - h, y - h, z}, {x + h, y - h, z}, {x + h, y + h, z}, {x - h, y + h, z}};
  card.faces = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  RenderOptions o;
  o.size = 128;
  o.hair_width_px = 8;  // 1 px at 128
  const ImageCamera camera(o.size);
  const std::vector<View> views = {View::kFront, View::kLeft, View::kBack, View::kRight};
  const std::vector<RenderResult> r = RenderViews(o, hair, &card, views);
  ASSERT_EQ(r.size(), 4u);
  auto column = [&](double model_x) {
    return static_cast<int>(camera.PointToPixel({model_x, 1.6, 0}).x());
  };
  const int row = static_cast<int>(camera.PointToPixel({0, 1.6, 0}).y());
  auto hair_near = [&](const RenderResult& x, int u) {
    float m = 0;
    for (int du = -1; du <= 1; ++du) m = std::max(m, x.mask.at(u + du, row));
    return m;
  };
  // Front: the strand at x = c + 0.1, the card at the centre, both seen (strand beside the card).
  EXPECT_GT(hair_near(r[0], column(c.x() + 0.1)), 0.45f);  // ≥ half covered
  EXPECT_EQ(r[0].bust_mask.at(column(c.x()), row), 1.0f);
  // Left: the strand's side faces the camera, so it sits on the axis, in front of the card, which
  // is seen edge-on at x = c − 0.1 (invisible).
  EXPECT_GT(hair_near(r[1], column(c.x())), 0.45f);  // ≥ half covered
  EXPECT_NEAR(r[1].depth.at(column(c.x()), row),
              (c.z() + 0.1 - ModelBox::Origin().z()) / ModelBox::Size().z(), 1e-3);
  // Back: strand at x = c − 0.1; the card is behind the axis, facing away (still drawn, no cull).
  EXPECT_GT(hair_near(r[2], column(c.x() - 0.1)), 0.45f);  // ≥ half covered
  EXPECT_EQ(hair_near(r[2], column(c.x() + 0.1)), 0.0f);
  // Right: the strand is behind the axis at x = c, hidden by nothing (no bust there).
  EXPECT_GT(hair_near(r[3], column(c.x())), 0.45f);  // ≥ half covered
  EXPECT_NEAR(r[3].depth.at(column(c.x()), row),
              (c.z() - 0.1 - ModelBox::Origin().z()) / ModelBox::Size().z(), 1e-3);
  // Growth direction: down in every view (the turn is about the vertical axis).
  for (const RenderResult& x : r) {
    int down = 0, hair_pixels = 0;
    for (int v = 0; v < o.size; ++v) {
      for (int u = 0; u < o.size; ++u) {
        if (x.mask.at(u, v) == 0) continue;
        ++hair_pixels;
        if (x.direction.at(u, v, 1) < -0.999f) ++down;
      }
    }
    EXPECT_GT(hair_pixels, 20);
    EXPECT_EQ(down, hair_pixels);
  }
}

}  // namespace
}  // namespace hairgan
