// The bust: head, neck and shoulders that every hairstyle is grown on (DESIGN.md §2).
//
// Frame: model space (metres, y up, +z towards the camera, the face looks along +z). The procedural
// bust follows the USC-HairSalon head (the head of the field's hairstyles and of Hair-GANs' lab
// data): head top y ≈ 1.887, chin y ≈ 1.61, head width ≈ 0.20 m without ears (≈ 0.23 m with ears),
// nose tip z ≈ 0.137, back of head z ≈ −0.12; its 68 landmarks lie within 4 mm rms of the USC
// head's (interocular distance 88 mm, eyes–mouth 0.87 and eyes–chin 1.44 of it); neck and
// shoulders reach |x| ≈ 0.28 at y ≈ 1.45, cut flat at y ≈ 1.40.
//
// A bust has
//   - an implicit surface: SignedDistance(p) < 0 inside, > 0 outside, in metres (exact near the
//     surface for the procedural bust up to the smoothing of its blends; a conservative bound far
//     from it, so sphere tracing is safe);
//   - a triangle mesh of the same surface, for rendering and export;
//   - 68 landmarks on the surface, in dlib's 68-point order (jaw 0–16, brows 17–26, nose 27–35,
//     eyes 36–47, mouth 48–67), for photo alignment;
//   - a scalp region (where roots may grow) with uniform root sampling;
//   - a pose: a rigid transform applied to all of the above (training poses, photo head rotation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hairgan {

// A triangle mesh: V is #V × 3 vertex positions (model space), F is #F × 3 vertex indices,
// counter-clockwise seen from outside (normals point out).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> faces;
};

// A root position on the scalp.
struct ScalpPoint {
  Eigen::Vector3d position;  // on the surface, model space (posed)
  Eigen::Vector3d normal;    // outward unit normal of the head surface there (posed)
  // Parameters in the bust's own (unposed) frame, measured from the head centre:
  double azimuth = 0;    // radians, angle about +y from the +z (face) direction; +π/2 is +x
  double elevation = 0;  // radians above the horizontal plane through the head centre
};

// Tunables of the procedural bust. Defaults give the USC-like head of the header comment.
struct BustOptions {
  double head_top_y = 1.887;          // m, highest point of the cranium
  double chin_y = 1.610;              // m, lowest point of the chin
  double head_half_width = 0.1009;    // m, half of the head width without ears
  double nose_tip_z = 0.137;          // m
  double head_back_z = -0.12;         // m, back of the head
  double shoulder_half_width = 0.28;  // m, |x| reached by the shoulders
  double shoulder_y = 1.45;           // m, height of the shoulder tops at their outer end
  double cut_y = 1.40;                // m, the bust is cut flat here
  double mesh_resolution = 0.004;     // m, edge length target of the generated mesh
  // Width of the cranium above the ears, as a fraction of the USC head's, (0.8, 1]: x is scaled
  // by it above cranium_narrow_top_y and by 1 at and below cranium_narrow_bottom_y (a smoothstep
  // between; bust/cranium_map.h), so the face below the brows, the landmarks used for alignment and
  // the ears keep their place. A photo whose head, hair included, is no wider than the bare USC
  // cranium at the temples gets a narrower one (photo/cranium_fit.h); training uses 1.
  double cranium_width_scale = 1.0;
  // Sideways shift of the cranium above the ears (m, [-0.03, 0.03]; +x = the subject's left),
  // blended in like the width (bust/cranium_map.h): a photo's head off the bust's centre line
  // (photo/cranium_fit.h); training uses 0.
  double cranium_shift_x = 0.0;
  double cranium_narrow_bottom_y = 1.765;  // m, reference head (ear tops ≈ 1.77, brows ≈ 1.78)
  double cranium_narrow_top_y = 1.805;     // m, reference head (the temples)
  void Check() const;                      // throws InvalidArgument on an impossible configuration
};

class Bust {
 public:
  // The project's procedural bust.
  static Bust Procedural(const BustOptions& options = {});
  // A user bust from a Wavefront OBJ (triangles or polygons, `v` and `f` records) in model space.
  // The mesh must be closed for the signed distance to be meaningful; landmarks are taken from the
  // procedural bust projected onto the loaded surface, the scalp from the procedural scalp region
  // projected likewise. Throws IoError / FormatError (naming the file and line).
  static Bust FromObj(const std::string& path);

  // The same bust moved rigidly: every query answers for the transformed surface.
  // `pose` maps unposed model space to posed model space.
  Bust Posed(const Eigen::Isometry3d& pose) const;
  const Eigen::Isometry3d& pose() const { return pose_; }

  // Signed distance in metres (< 0 inside).
  double SignedDistance(const Eigen::Vector3d& p) const;
  // Outward unit normal (normalised gradient of the signed distance) at or near the surface.
  Eigen::Vector3d Normal(const Eigen::Vector3d& p) const;
  // Distance t ∈ [0, t_max] along origin + t·direction (unit direction) to the first surface hit.
  std::optional<double> RayCast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double t_max) const;
  // Moves a point that lies inside the bust (or closer than `margin` to it) to the surface offset
  // by `margin` along the normal; points already outside that margin are returned unchanged.
  Eigen::Vector3d PushOutside(const Eigen::Vector3d& p, double margin) const;

  // Mesh of the posed surface.
  TriangleMesh Mesh() const;
  // 68 landmarks (posed), dlib order.
  std::vector<Eigen::Vector3d> Landmarks() const;
  // Centre of the head (posed), the origin of the scalp parameters.
  Eigen::Vector3d HeadCenter() const;

  // True when p (posed) lies within `tolerance` of the scalp region of the surface.
  bool OnScalp(const Eigen::Vector3d& p, double tolerance = 1e-3) const;
  // `count` roots spread uniformly (stratified / blue-noise, by area) over the scalp region;
  // deterministic for a seed.
  std::vector<ScalpPoint> SampleScalp(int count, uint64_t seed) const;
  // Scalp region area in m².
  double ScalpArea() const;
  // True when both busts use one shape object (Procedural with equal options while one is alive,
  // or a posed copy), whatever their poses.
  bool SharesShapeWith(const Bust& other) const { return shape_ == other.shape_; }

  // Implementation detail shared by the procedural and the mesh bust (defined in bust.cc).
  struct Shape;

 private:
  Bust(std::shared_ptr<const Shape> shape, const Eigen::Isometry3d& pose);
  // Unposed frame ← posed frame; queries skip the transform when the pose is the identity.
  Eigen::Vector3d ToShape(const Eigen::Vector3d& p) const {
    return identity_ ? p : Eigen::Vector3d(inverse_rotation_ * p + inverse_translation_);
  }
  std::shared_ptr<const Shape> shape_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d inverse_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d inverse_translation_ = Eigen::Vector3d::Zero();
  bool identity_ = true;
};

// Orthographic bust depth map at size S (DESIGN.md §2 camera, §3 channel 3):
// depth[v·S + u] = (z_surface − z_min) / D_box at the front-most surface point seen through pixel
// (u, v)'s centre, so nearer is brighter; exactly 0 where the ray misses the bust.
std::vector<float> BustDepthMap(const Bust& bust, int size);

// Wavefront OBJ of a triangle mesh: `v x y z` records, then `f a b c` (1-based). Atomic write.
void WriteMeshObj(const std::string& path, const TriangleMesh& mesh);
// Reads the `v` and `f` records of an OBJ (polygons fan-triangulated; `f a/b/c` forms and negative
// indices accepted; other records ignored). Throws IoError when the file cannot be read and
// FormatError naming the file, line and problem when a record is malformed, an index is out of
// range, or there are no faces.
TriangleMesh ReadMeshObj(const std::string& path);

}  // namespace hairgan
