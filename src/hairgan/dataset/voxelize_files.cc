#include "hairgan/dataset/voxelize_files.h"

#include <algorithm>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/dataset/volume_preview.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"
#if HAIRGAN_HAS_VDB
#include "hairgan/io/volume_vdb.h"
#endif

namespace hairgan {

void VoxelizeFilesOptions::Check() const {
  CheckArgument(!npy.empty() || !vdb.empty(), "voxelize: give -o OUT.npy and/or --vdb OUT.vdb");
  CheckArgument(npy.empty() || FileExtension(npy) == ".npy",
                "voxelize: -o " + npy + ": the output must end in .npy");
#if !HAIRGAN_HAS_VDB
  CheckArgument(vdb.empty(),
                "voxelize: --vdb: this build has no OpenVDB (HAIRGAN_WITH_VISION=OFF)");
#endif
  CheckArgument(vdb.empty() || FileExtension(vdb) == ".vdb",
                "voxelize: --vdb " + vdb + ": the file must end in .vdb");
  voxelize.Check();
  GetPreset(preset);  // throws for an unknown name
}

VoxelizedFile VoxelizeFile(const VoxelizeFilesOptions& options, const std::string& strands_path,
                           const Bust* bust) {
  options.Check();
  const VoxelGrid grid(GetPreset(options.preset));
  VoxelizedFile out;
  out.hair = ReadHairModel(strands_path);
  const Stopwatch stopwatch;
  out.volume = VoxelizeStrands(options.voxelize, out.hair, grid, bust, &out.stats);
  out.seconds = stopwatch.Seconds();
  if (!options.npy.empty()) WriteVolumeNpy(options.npy, out.volume, options.int8);
#if HAIRGAN_HAS_VDB
  if (!options.vdb.empty()) WriteVolumeVdb(options.vdb, out.volume);
#endif
  if (!options.preview.empty()) {
    const int scale = std::max(1, 512 / grid.height());
    WritePng(options.preview + "_depth.png",
             OrientationSliceImage(out.volume, SliceAxis::kDepth, grid.depth() / 2, scale));
    WritePng(options.preview + "_column.png",
             OrientationSliceImage(out.volume, SliceAxis::kColumn, grid.width() / 2, scale));
    WritePng(options.preview + "_row.png",
             OrientationSliceImage(out.volume, SliceAxis::kRow, grid.height() / 3, scale));
  }
  return out;
}

}  // namespace hairgan
