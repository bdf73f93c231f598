// Rough shape of a hairstyle: the solid that the strands must fill (paper §6.2, DESIGN.md §1).
//
// Input: an orientation volume Y [3, D, H, W] (core/types.h; occupancy = ‖v‖ > 0.5) on the voxel
// grid of its size (core/model_space.h VoxelGrid: it covers the fixed model box).
// Steps: occupancy → small islands removed (26-connected components below a volume) → small holes
// closed (6-connected empty components enclosed by hair, below a volume) → exact Euclidean signed
// distance of the cleaned voxel set (voxel centres, ±half a voxel) → Gaussian smoothing of that
// distance (a stand-in for the paper's Poisson smoothing: it rounds the stair steps of the voxels;
// a sphere of radius R shrinks by about σ²/R), capped so that thin sheets of hair are not eroded
// → a smooth signed distance, sampled trilinearly.
// The zero level set is the rough surface; MeshRoughShape extracts it with marching tetrahedra
// (closed, consistently oriented, every edge shared by exactly two triangles).
//
// Frame: model space, metres, y up, +z towards the camera.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"  // TriangleMesh
#include "hairgan/core/model_space.h"
#include "hairgan/core/types.h"

namespace hairgan {

namespace synth_internal {
class Lattice;
}

struct RoughShapeOptions {
  // σ of the Gaussian applied to the voxel signed distance, in voxels of the volume grid, [0, 4];
  // 0 keeps the stair steps. 1 voxel rounds them without eating thin locks.
  double smoothing_voxels = 1.0;
  // Thin-lock guard, in voxels, [0, 1]: the smoothed distance is capped at the unsmoothed one plus
  // this, so a sheet one voxel thick (whose smoothed distance would be positive everywhere) stays
  // inside the shape. 1 disables the guard.
  double thin_keep_voxels = 0.3;
  // Occupied 26-connected components smaller than this volume (m³, ≥ 0) are removed ...
  double min_island_volume = 2e-6;
  // ... and so are components smaller than this fraction of the largest one, [0, 1].
  double min_island_fraction = 0.02;
  // Enclosed empty 6-connected components up to this volume (m³, ≥ 0) are filled. The head is
  // never enclosed (the face and neck stay open), so its volume (≈ 3·10⁻³ m³) is far above this.
  double max_hole_volume = 1e-4;
  void Check() const;  // throws InvalidArgument naming the field
};

// The cleaned, smoothed shape. Cheap to copy (shared immutable data).
class RoughShape {
 public:
  // Smoothed signed distance in metres at a model-space point: < 0 inside. Exact to about half a
  // voxel near the surface; outside the padded grid it answers the (positive) border value.
  double SignedDistance(const Eigen::Vector3d& p) const;
  bool Inside(const Eigen::Vector3d& p) const { return SignedDistance(p) < 0; }
  // Outward unit normal (normalised gradient of the signed distance); +y where it vanishes.
  Eigen::Vector3d Normal(const Eigen::Vector3d& p) const;

  const VoxelGrid& grid() const;
  // The cleaned occupancy of voxel (d, h, w) of the volume grid.
  bool Occupied(int d, int h, int w) const;
  int64_t OccupiedCount() const;
  double OccupiedVolume() const;  // m³
  int64_t removed_island_voxels() const;
  int64_t filled_hole_voxels() const;

  struct Data;
  explicit RoughShape(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;
};

// Builds the rough shape of a [3, D, H, W] orientation volume (D, H, W of a VoxelGrid). Throws
// InvalidArgument for a volume of the wrong shape or with no occupied voxel.
RoughShape BuildRoughShape(const RoughShapeOptions& options, const Volume& volume);

// The zero level set as a closed triangle mesh (model space, counter-clockwise seen from outside),
// extracted by marching tetrahedra on the signed-distance lattice refined `refinement` times
// (1–4; 2 gives ≈ 3 mm triangles at the paper preset).
TriangleMesh MeshRoughShape(const RoughShape& shape, int refinement = 2);

// Total area (m²) of a triangle mesh.
double MeshArea(const TriangleMesh& mesh);
// Writes a mesh as Wavefront .obj or binary little-endian .ply (chosen by the extension). Atomic.
// Throws InvalidArgument for another extension, IoError when the file cannot be written.
// (mesh_file.cc; the mesher is rough_shape.cc.)
void WriteMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace hairgan
