// The analytic signed distance of the procedural bust (internal to the bust layer).
//
// The surface is a smooth union of analytic primitives (ellipsoids, capsules, cones, a rounded
// box) laid out on a reference head (the defaults of BustOptions) and mapped onto the requested
// proportions by a per-axis affine map of the head, after an x scale of the cranium above the ears
// that varies with the height (BustOptions::cranium_width_scale); the body follows the shoulder
// options and is cut by the plane y = cut_y. Values are exact for single primitives and a close
// (slightly conservative) estimate in the blends. Model space, metres, the face looks along +z; the
// subject's right side is −x.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hairgan/bust/bust.h"

namespace hairgan::bust_internal {

class ProceduralSdf {
 public:
  explicit ProceduralSdf(const BustOptions& options);

  // Whole bust: head, ears, neck, shoulders, cut flat at cut_y.
  double Distance(const Eigen::Vector3d& p) const;
  // Cranium and face only (no ears, neck, body): its front-view outline is the jaw line of the
  // landmarks.
  double FaceDistance(const Eigen::Vector3d& p) const;
  // Distance to the nearer ear.
  double EarDistance(const Eigen::Vector3d& p) const;
  // Scalp parameters (see ScalpPoint) of a point relative to the head centre.
  void AzimuthElevation(const Eigen::Vector3d& p, double* azimuth, double* elevation) const;
  // True when a surface point lies in the scalp region: above the hairline (a function of the
  // azimuth: forehead, temples, sideburns, above the ears, nape), and not on or next to an ear.
  bool InScalpRegion(const Eigen::Vector3d& p) const;
  // Centre of the head: the scalp parameters' origin.
  Eigen::Vector3d HeadCenter() const;
  // Box holding the whole surface.
  Eigen::AlignedBox3d Bounds() const;
  // 2D front-view template (x, y) of the 68 landmarks, dlib order, on the reference head (map with
  // FromReference); each landmark is the face surface point seen at (x, y) from the front.
  static const double kLandmarkTemplate[68][2];
  // Maps a reference-head point to the configured head (identity for default options) and back.
  Eigen::Vector3d FromReference(const Eigen::Vector3d& q) const;
  Eigen::Vector3d ToReference(const Eigen::Vector3d& p) const;

 private:
  double HeadReference(const Eigen::Vector3d& q, bool ears, bool* near_ear) const;
  // Reference-head distance d_ref at reference point q → model-space distance: the factor
  // (min_scale_ over the stretch of the cranium's narrowing there).
  double DistanceScale(const Eigen::Vector3d& q, double d_ref) const;
  double Body(const Eigen::Vector3d& p) const;

  BustOptions o_;
  Eigen::Vector3d scale_;       // configured = reference-anchor + scale · (reference − anchor)
  Eigen::Vector3d anchor_ref_;  // reference-frame anchor
  Eigen::Vector3d anchor_;      // configured anchor
  double min_scale_;
  Eigen::Vector3d head_bound_centre_;  // sphere holding the whole head (ears included)
  double head_bound_radius_;
  double body_top_;  // no body part reaches above this height
};

}  // namespace hairgan::bust_internal
