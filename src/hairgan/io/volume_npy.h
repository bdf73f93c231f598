// Orientation volumes (DESIGN.md §3: [C, D, H, W], C = 3) as NumPy .npy files (core/npy.h), the
// format of volume.npy, training targets Y and `hairgan voxelize` / `predict`; the OpenVDB form is
// volume_vdb.h.
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Writes `volume` with shape [C, D, H, W]: float32, or with `int8` round(v · 127) clamped to
// [−127, 127]. Atomic (core/file_util.h).
void WriteVolumeNpy(const std::string& path, const Volume& volume, bool int8 = false);

// Reads a float32 or int8 (÷ 127) array of 4 dimensions into a Volume. Throws IoError for a file
// that cannot be read, FormatError (naming it) for another shape, uint8 or a non-finite value.
Volume ReadVolumeNpy(const std::string& path);

}  // namespace hairgan
