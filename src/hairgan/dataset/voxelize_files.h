// `hairgan voxelize` as one call: a strand file → its orientation volume Y (voxelize.h) written as
// .npy (io/volume_npy.h WriteVolumeNpy: float32, or int8 = round(127 v)), optionally .vdb (io/
// volume_vdb.h, in builds with OpenVDB) and three middle-slice previews (volume_preview.h):
// PREFIX_depth.png (depth slice D/2), PREFIX_column.png (column W/2), PREFIX_row.png (row H/3),
// RGB = (v + 1)/2, black outside hair, scaled to about 512 pixels high.
#pragma once

#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/dataset/voxelize.h"

namespace hairgan {

struct VoxelizeFilesOptions {
  VoxelizeOptions voxelize;
  std::string preset = "cpu";  // grid size (core/model_space.h GetPreset)
  std::string npy;             // output .npy ("" = none)
  bool int8 = false;           // store the .npy as int8, round(v · 127)
  std::string vdb;             // output .vdb ("" = none); only in builds with OpenVDB
  std::string preview;         // prefix of the three slice previews ("" = none)
  // Throws InvalidArgument: neither npy nor vdb, a wrong extension, a .vdb without OpenVDB, an
  // unknown preset, bad voxelize options.
  void Check() const;
};

struct VoxelizedFile {
  HairModel hair;  // the strands read
  Volume volume;   // [3, D, H, W]
  VoxelizeStats stats;
  double seconds = 0;  // wall-clock time of VoxelizeStrands
};

// Reads `strands_path` (io/strand_io.h ReadHairModel), voxelises it on the preset's grid with
// `bust` (may be null: no bust, its inside is not kept empty) and writes the files of the options.
VoxelizedFile VoxelizeFile(const VoxelizeFilesOptions& options, const std::string& strands_path,
                           const Bust* bust);

}  // namespace hairgan
