// OpenVDB volume files (.vdb) of orientation volumes, for Blender / Houdini (DESIGN.md §3).
//
// A written file holds two grids in model-space metres (world coordinates, y up, +z towards the
// camera), so the volume appears in place around a bust loaded in the same frame:
//   "orientation"  Vec3SGrid: the (x, y, z) unit growth direction (root → tip) of each occupied
//                  voxel; active exactly in occupied voxels (‖v‖ > 0.5), background (0, 0, 0);
//                  vector type "invariant" (directions, not moved by the transform).
//   "occupancy"    FloatGrid: 1 in the same active voxels, background 0; grid class fog volume
//                  (Blender shows it as a density).
// Transform: uniform scale = voxel edge s, with the centre of VDB voxel (i, j, k) at
//     (org.x + (i + 0.5)·s, org.y + (j + 0.5)·s, org.z + (k + 0.5)·s),   org = ModelBox::Origin(),
// and i = w, j = H − 1 − h, k = D − 1 − d for Volume voxel (d, h, w): VDB index axes follow
// +x, +y, +z, while a Volume's rows count down from the top and its depth slices back from the
// camera (core/model_space.h).
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Writes a [3, D, H, W] volume whose shape is a model-box grid (any preset: H = W, D = 3H/4).
// Atomic (a temporary file next to `path`, renamed when complete). Throws InvalidArgument for a
// bad shape, IoError when the file cannot be written.
void WriteVolumeVdb(const std::string& path, const Volume& volume);

// Reads the "orientation" grid of a .vdb file back into a [3, D, H, W] volume. The grid's voxel
// size chooses D, H, W (the model box cut into voxels of that size); every active voxel must lie on
// that lattice and inside the box. Voxels are copied as stored (not renormalised). Throws IoError
// for a missing or unreadable file, FormatError (naming the file) for a file that is not VDB, has
// no Vec3s "orientation" grid, or whose transform is not such a model-box lattice.
Volume ReadVolumeVdb(const std::string& path);

}  // namespace hairgan
