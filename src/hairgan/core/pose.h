// Poses of hair and bust in model space: the training poses (paper §4.2, DESIGN.md §6 data: each
// hairstyle and its mirror image, rotated about the model-box centre by random angles, X ±15°,
// Y ±30°, Z ±20°) and the head rotation r a photo is aligned with (photo/align.h).
//
// A pose maps model space (metres, y up, +z towards the camera) onto itself:
//     p' = C + R · (M · p − C)
// with C = ModelBox::Center(), M = diag(−1, 1, 1) when `mirror` is set (else the identity) and
// R = Rz(angle_z) · Ry(angle_y) · Rx(angle_x) (right-handed rotations about the model axes through
// C; X is applied first, then Y, then Z).
//
// Mirror: x → −x about the plane x = 0, the bust's plane of symmetry (NOT about the box centre,
// whose x is −7 mm), so a mirrored hairstyle still sits on the bust. Only point coordinates change:
// the strands keep their order in the model and their root → tip point order, so growth
// directions stay root → tip and their x component flips (curls change handedness, as in a mirror).
// The procedural bust is symmetric about x = 0, so its mirror image is itself: bust/pose_bust.h
// PoseBust applies only the rotation. (A user bust loaded from an OBJ is generally not symmetric;
// PoseBust ignores the mirror for it as well.)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hairgan/core/random.h"
#include "hairgan/core/types.h"

namespace hairgan {

struct PoseOptions {
  // Rotation ranges: each angle is uniform in [−max, +max], degrees, in [0, 180].
  double max_angle_x_deg = 15.0;  // about x (nodding)
  double max_angle_y_deg = 30.0;  // about y (turning)
  double max_angle_z_deg = 20.0;  // about z (tilting)
  // Probability that a pose is mirrored, in [0, 1].
  double mirror_probability = 0.5;

  void Check() const;  // throws InvalidArgument naming the field
};

struct Pose {
  double angle_x_deg = 0, angle_y_deg = 0, angle_z_deg = 0;  // degrees, see the header comment
  bool mirror = false;

  // R (3 × 3, orthonormal, det +1).
  Eigen::Matrix3d RotationMatrix() const;
  // The rotation about the box centre alone: p ↦ C + R (p − C).
  Eigen::Isometry3d Rotation() const;
  // The whole pose, mirror included: p ↦ C + R (M p − C). Its linear part R·M has det −1 when
  // mirrored (an Eigen::Isometry3d holds any orthogonal linear part; inverse() is exact).
  Eigen::Isometry3d Transform() const;
  // The linear part R·M, which maps growth directions.
  Eigen::Matrix3d Linear() const;
};

// A pose with angles uniform in the option ranges and a mirror flag drawn with the option's
// probability. Draws exactly 4 numbers from `rng` (x, y, z angle, mirror), in that order.
Pose RandomPose(Rng& rng, const PoseOptions& options = {});

// The hair model moved by the pose (every point mapped by Transform(); see the header comment).
HairModel ApplyPose(const Pose& pose, const HairModel& hair);

// An orientation volume [3, D, H, W] (any preset) moved by the pose: output voxel centre q takes
// the sample of the input at Transform()⁻¹ q under resample_volume.h's kUnitOccupancy rule
// (occupied where the interpolated occupancy ≥ 0.5; the interpolated direction normalised, then
// mapped by Linear()); empty outside the input grid. Occupied output voxels hold unit vectors,
// others 0.
// Throws InvalidArgument when the volume does not have 3 channels or a valid grid shape.
Volume ApplyPose(const Pose& pose, const Volume& volume);

}  // namespace hairgan
