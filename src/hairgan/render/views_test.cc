#include "hairgan/render/views.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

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

}  // namespace
}  // namespace hairgan
