#include "hairgan/synth/synthesize_files.h"

#include <algorithm>
#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"
#include "hairgan/render/views.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

namespace fs = std::filesystem;

namespace {

void Advance(Progress* progress) {
  if (progress) progress->Advance();
}

}  // namespace

void SynthesisFilesOptions::Check() const {
  synthesis.Check();
  CheckArgument(!strand_formats.empty(), "synthesize: no strand format to write");
  const std::vector<std::string> known = WritableStrandExtensions();
  for (const std::string& f : strand_formats) {
    CheckArgument(std::find(known.begin(), known.end(), f) != known.end(),
                  "synthesize: unknown strand format '" + f + "'");
  }
  CheckArgument(
      !rough_shape || (mesh_refinement >= 1 && mesh_refinement <= 4),
      "synthesize: mesh refinement must be in 1 .. 4, got " + std::to_string(mesh_refinement));
  CheckArgument(preview_size >= 0 && preview_size <= 32768,
                "synthesize: preview size must be in 0 .. 32768 (0 = none), got " +
                    std::to_string(preview_size));
}

SynthesisResult SynthesizeFiles(const SynthesisFilesOptions& options,
                                const std::string& volume_path, const std::string& maps_dir,
                                const Bust& bust, const std::string& output_dir,
                                Progress* progress) {
  options.Check();
  const Volume volume = ReadVolumeNpy(volume_path);
  CheckOrientationVolume(volume, volume_path);
  Maps maps;
  if (!maps_dir.empty()) maps = ReadOrientationPngs(maps_dir);
  MakeDirectories(output_dir);
  const fs::path out(output_dir);

  SynthesisResult result = SynthesizeHair(options.synthesis, volume, bust,
                                          maps_dir.empty() ? nullptr : &maps, volume_path);
  Advance(progress);
  CheckArgument(
      !result.hair.strands.empty(),
      volume_path + ": the rough shape covers no part of the scalp: no strand could grow");
  for (const std::string& ext : options.strand_formats)
    WriteHairModel((out / ("hair" + ext)).string(), result.hair);
  Advance(progress);
  if (options.rough_shape) {
    WriteMesh((out / "rough_shape.obj").string(),
              MeshRoughShape(result.shape, options.mesh_refinement));
    Advance(progress);
  }
  if (options.preview_size > 0) {
    RenderOptions render;
    render.size = options.preview_size;
    const std::vector<View> views = {View::kFront, View::kLeft, View::kBack};
    const char* names[] = {"front", "side", "back"};
    const std::vector<RenderResult> pictures = RenderViews(render, result.hair, &bust, views);
    for (size_t i = 0; i < pictures.size(); ++i)
      WritePng((out / (std::string("preview_") + names[i] + ".png")).string(), pictures[i].color);
    Advance(progress);
  }
  return result;
}

}  // namespace hairgan
