// `hairgan synthesize` as one call: an orientation volume file (and optionally the image maps of
// a folder) → strands on a bust, written into a folder with the rough shape and previews.
//
//   VOLUME.npy [3, D, H, W] (io/volume_npy.h ReadVolumeNpy: float32 or int8 ÷ 127)
//   + MAPS/Ori.png, Conf.png (optional; io/maps_io.h ReadOrientationPngs: warp + deformation)
//   ──SynthesizeHair (synthesize.h)──► strands (model space, metres, y up, root first)
//   ──► OUT/hair.<ext> per strand format, OUT/rough_shape.obj (optional),
//       OUT/preview_front.png, preview_side.png (the subject's left), preview_back.png (optional)
#pragma once

#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/progress.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {

struct SynthesisFilesOptions {
  SynthesisOptions synthesis;
  // Strand files written as hair<ext>: any of io/strand_io.h WritableStrandExtensions().
  std::vector<std::string> strand_formats = {".data", ".hair"};
  bool rough_shape = false;  // also write rough_shape.obj (MeshRoughShape)
  int mesh_refinement = 1;   // its lattice subdivision, 1 .. 4 (checked with rough_shape)
  int preview_size = 512;    // pixels of each preview, 0 .. 32768; 0 = no previews
  void Check() const;        // throws InvalidArgument naming the field
};

// Reads `volume_path` (and `maps_dir` unless empty), synthesises on `bust` and writes `output_dir`
// (created) as in the header comment. `progress` (may be null) advances once after the synthesis,
// once after the strand files, and once after each of the rough shape and the previews when they
// are written. Throws the readers' IoError / FormatError, InvalidArgument for a volume that is
// not an orientation volume (CheckOrientationVolume) or from which no strand grows.
SynthesisResult SynthesizeFiles(const SynthesisFilesOptions& options,
                                const std::string& volume_path, const std::string& maps_dir,
                                const Bust& bust, const std::string& output_dir,
                                Progress* progress = nullptr);

}  // namespace hairgan
