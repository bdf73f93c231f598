#include "hairgan/photo/growth_prior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hairgan/bust/bust.h"
#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {
namespace {

const Bust& TestBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

Eigen::Vector2d At(const DirectionField& f, const ImageCamera& camera, double x, double y) {
  const Eigen::Vector2d uv = camera.PointToPixel({x, y, 0});
  const size_t i = static_cast<size_t>(uv.y()) * f.width + static_cast<size_t>(uv.x());
  return {f.dx[i], f.dy[i]};
}

TEST(GrowthPrior, PointsAwayFromTheCrownAndDownBelow) {
  const int s = 256;
  const ImageCamera camera(s);
  const DirectionField f = GrowthPrior({}, TestBust(), s);
  const Eigen::Vector3d c = TestBust().HeadCenter();
  // Head top of the procedural bust: y = 1.887; crown 0.8 of the way up from the centre.
  const double crown_y = c.y() + 0.8 * (1.887 - c.y());
  // Above the crown: up. Beside it at its height: sideways, outward.
  const Eigen::Vector2d above = At(f, camera, c.x(), crown_y + 0.05);
  EXPECT_GT(above.y(), 0.99);
  const Eigen::Vector2d left = At(f, camera, c.x() - 0.12, crown_y);
  EXPECT_LT(left.x(), -0.99);
  const Eigen::Vector2d right = At(f, camera, c.x() + 0.12, crown_y);
  EXPECT_GT(right.x(), 0.99);
  // On the forehead (below the crown, above the centre): downwards and slightly outward.
  const Eigen::Vector2d forehead = At(f, camera, c.x() + 0.03, c.y() + 0.04);
  EXPECT_LT(forehead.y(), -0.8);
  EXPECT_GT(forehead.x(), 0.0);
  // Well below the head centre: straight down.
  const Eigen::Vector2d shoulder = At(f, camera, c.x() + 0.15, c.y() - 0.15);
  EXPECT_NEAR(shoulder.x(), 0.0, 1e-6);
  EXPECT_NEAR(shoulder.y(), -1.0, 1e-6);
  // Unit vectors everywhere.
  for (size_t i = 0; i < f.dx.size(); ++i) ASSERT_NEAR(std::hypot(f.dx[i], f.dy[i]), 1.0, 1e-5);
}

TEST(GrowthPrior, FollowsTheHeadRoll) {
  // Rolled 20° about z (the training-pose convention): the "above the crown" direction turns
  // with the head.
  Pose pose;
  pose.angle_z_deg = 20;
  const Bust posed = PoseBust(pose, TestBust());
  const int s = 256;
  const ImageCamera camera(s);
  const DirectionField f = GrowthPrior({}, posed, s);
  const Eigen::Vector3d c = posed.HeadCenter();
  const Eigen::Vector3d up = pose.RotationMatrix() * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d p = c + 0.2 * up;  // above the crown along the rolled axis
  const Eigen::Vector2d d = At(f, camera, p.x(), p.y());
  EXPECT_NEAR(std::atan2(-d.x(), d.y()) * 180 / M_PI, 20.0, 2.0);
}

TEST(GrowthPrior, OptionsAreChecked) {
  GrowthPriorOptions bad;
  bad.blend_top_m = -0.1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
