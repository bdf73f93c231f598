// Standard views of a hair model: the model (and bust) turned about the vertical axis through the
// model-box centre (ModelBox::Center()), then rendered with the fixed camera of DESIGN.md §2.
//
// The subject faces +z (the camera). A turn by yaw θ is the rotation about +y (right-handed:
// x' = x cos θ + z sin θ, z' = −x sin θ + z cos θ) about the axis x = c.x, z = c.z:
//   front   θ =    0°  we see the face;
//   left    θ =  −90°  we see the subject's LEFT side (their left ear; the nose points to the
//                      picture's left);
//   back    θ =  180°  we see the back of the head;
//   right   θ =  +90°  we see the subject's RIGHT side (the nose points to the picture's right).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/render/render.h"

namespace hairgan {

class Bust;

enum class View { kFront, kLeft, kBack, kRight };

// "front", "left", "back", "right".
std::string ViewName(View view);
// Inverse of ViewName (exact, lower case); throws InvalidArgument listing the names.
View ParseView(const std::string& name);
// A comma-separated list ("front,left,back,right"); throws InvalidArgument on an empty list or an
// unknown name.
std::vector<View> ParseViews(const std::string& comma_list);

// Yaw of a view in degrees (see the header comment).
double ViewYawDegrees(View view);
// Rotation by `yaw_degrees` about the vertical axis through ModelBox::Center(), as a rigid
// transform of model space.
Eigen::Isometry3d YawAboutBoxCenter(double yaw_degrees);
// Transform of a view: YawAboutBoxCenter(ViewYawDegrees(view)).
Eigen::Isometry3d ViewTransform(View view);

// Every strand point moved by `transform` (root → tip order kept, 1-point strands kept).
HairModel TransformHair(const HairModel& hair, const Eigen::Isometry3d& transform);

// Renders one picture per view: the hair and the bust (Bust::Posed, composed with its current pose;
// null = no bust) turned by ViewTransform, with options.head_center moved along. Returns the full
// results in the order of `views`.
std::vector<RenderResult> RenderViews(const RenderOptions& options, const HairModel& hair,
                                      const Bust* bust, const std::vector<View>& views);

}  // namespace hairgan
