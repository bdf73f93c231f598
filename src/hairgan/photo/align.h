// Fitting the bust to the facial landmarks of a photo (paper §6.1) and warping the photo into
// model space (DESIGN.md §2).
//
// The paper splits the fit into s (scale) and t (translation), applied to the IMAGE, and r
// (rotation), applied to the BUST so that its depth map matches the head in the photo. Here:
//   photo pixel q (continuous, centre of pixel (u, v) at (u + 0.5, v + 0.5))
//     ↦ model-space image pixel m = s·q + t   (the S × S orthographic image of core/model_space.h;
//                                              no in-plane rotation: a tilted head is a rotation of
//                                              the bust about z, as in the training poses)
//   bust landmark L (3D, unposed) ↦ posed L' = C + R (L − C), C = ModelBox::Center(), R the
//     rotation of a core/pose.h Pose (R = Rz·Ry·Rx, mirror off), i.e. the convention of the
//     training poses, so a photo pose is one the network has seen when it lies in their ranges;
//   the fit minimises Σ_i w_i ρ(‖s·q_i + t − Π(L'_i)‖) over s, t and the three angles, Π the
//     orthographic projection PointToPixel, ρ Huber's loss (iteratively reweighted least squares,
//     Levenberg–Marquardt steps), w_i the landmark group weights of AlignOptions.
//
// Landmarks used (dlib 68 order, see face.h): the eyes (36–47) and the nose (27–35) with weight
// 1: they sit on rigid bone and are placed most reliably by the predictor; the mouth (48–67) with
// 0.5 (expressions move it); the jaw line (0–16) with 0.5 (it is an outline, whose points slide on
// the face as the head turns, and the predictor places it least precisely, but it fixes the face
// width and so the scale robustly); the brows (17–26) with 0 (they move with expression and
// their height differs between people). Huber's loss caps the pull of any single badly placed
// landmark.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "hairgan/core/pose.h"
#include "hairgan/core/types.h"

namespace hairgan {

class Bust;

struct AlignOptions {
  // Landmark group weights (≥ 0; see the header comment).
  double eye_weight = 1.0;
  double nose_weight = 1.0;
  double mouth_weight = 0.5;
  double jaw_weight = 0.5;
  double brow_weight = 0.0;
  // Huber threshold of a landmark residual, metres in model space (> 0): residuals beyond it
  // count linearly, not quadratically.
  double huber_m = 0.004;
  // Gaussian prior σ on the pitch (angle about x, nodding), degrees (0 = none): adds
  // P·(angle_x / σ)² to the cost, P = Σ landmark weights · huber², so a pitch of σ costs as much as
  // every landmark off by the Huber threshold. In an orthographic fit the pitch is the weakly
  // determined angle: it only changes vertical proportions, which differ between faces (and
  // between a face and the bust), so without a prior such differences become spurious nods
  // (astronaut: −11.3° without, −3.9° with σ = 10°, for a face looking straight at the camera).
  // Roll and yaw are well determined by the eye line and the nose and have no prior.
  double pitch_prior_deg = 10.0;
  // Fit the head rotation (false: s and t only, the bust stays unposed).
  bool fit_rotation = true;
  // Clamp the fitted angles to the ranges of the training poses (core/pose.h PoseOptions
  // defaults: x ±15°, y ±30°, z ±20°; s and t are refitted after a clamp): the network never saw
  // heads turned further.
  bool clamp_to_training_range = true;
  // Gauss-Newton / Levenberg–Marquardt iterations (1 .. 200).
  int iterations = 50;

  void Check() const;  // throws InvalidArgument naming the field
};

struct Alignment {
  int size = 0;  // S of the model-space image that scale / translation refer to
  // photo pixel q ↦ model-space image pixel s·q + t (continuous coordinates at size S).
  double scale = 1.0;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  // The head rotation applied to the bust: angles (degrees, Pose convention, mirror false),
  // its matrix R, and the rigid transform p ↦ C + R (p − C) (= pose.Rotation(); give it to
  // Bust::Posed, or use bust/pose_bust.h PoseBust(pose, bust)).
  Pose pose;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d bust_pose = Eigen::Isometry3d::Identity();
  // Root mean square of the landmark residuals (landmarks with weight > 0), model-image pixels at
  // `size` and metres.
  double landmark_rms_px = 0;
  double landmark_rms_m = 0;
  bool clamped = false;  // an angle was clamped to the training range

  Eigen::Vector2d PhotoToModel(const Eigen::Vector2d& q) const { return scale * q + translation; }
  Eigen::Vector2d ModelToPhoto(const Eigen::Vector2d& m) const { return (m - translation) / scale; }
  // The same alignment for another image size (pixel coordinates scale by new_size / size).
  Alignment Resized(int new_size) const;
};

// Orthographic projection (model-space image pixels at `size`, continuous) of the bust's 68
// landmarks after the rotation `pose` (pose.Rotation() composed after the bust's own pose).
std::vector<Eigen::Vector2d> ProjectBustLandmarks(const Bust& bust, const Pose& pose, int size);

// The fit of the header comment. `landmarks`: 68 photo-pixel points in dlib order (face.h);
// throws InvalidArgument for another count or a size < 16.
Alignment AlignToBust(const AlignOptions& options, const std::vector<Eigen::Vector2d>& landmarks,
                      const Bust& bust, int size);

// The photo resampled into the S × S model-space image (S = size; `alignment` may be of any size):
// pixel (u, v) takes the photo at ModelToPhoto(u + 0.5, v + 0.5), bilinear, after an area
// pre-filter when the photo is shrunk (scale < 1), so hair texture does not alias. RGB in [0, 1]
// (as many channels as the photo). Pixels that fall outside the photo are 0; `coverage`, when
// given, receives S·S bytes [v·S + u], 1 where the pixel lies inside the photo.
Image WarpToModelSpace(const Image& photo, const Alignment& alignment, int size,
                       std::vector<uint8_t>* coverage = nullptr);

// A mask of the photo's size (width·height bytes, non-zero = set) resampled like the photo
// (bilinear, thresholded at one half); 0 outside the photo.
std::vector<uint8_t> WarpMaskToModelSpace(const std::vector<uint8_t>& mask, int width, int height,
                                          const Alignment& alignment, int size);

}  // namespace hairgan
