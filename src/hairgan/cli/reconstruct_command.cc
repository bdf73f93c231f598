// hairgan reconstruct: photo → 3D strand hair (pipeline/reconstruct.h), the main job.
#include <cstdio>
#include <filesystem>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/cli/photo_options.h"
#include "hairgan/cli/strand_options.h"
#include "hairgan/cli/synthesis_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/progress.h"
#include "hairgan/pipeline/reconstruct.h"
#include "hairgan/pipeline/reconstruction_output.h"

namespace hairgan::cli {
namespace {

struct ReconstructArgs {
  std::string photo, output, bust_obj, formats = "data,hair,usda,ply";
  bool quiet = false;
  ReconstructOptions options;
  OutputOptions output_options;
};

void RunReconstruct(ReconstructArgs& args) {
  args.output_options.strand_formats = ParseStrandFormats(args.formats);
  args.output_options.Check();
  args.options.Check();
  const Bust bust = LoadBust(args.bust_obj);

  Progress progress("reconstruct", 3, args.quiet);
  Reconstruction r = Reconstruct(args.options, args.photo, bust);
  progress.Advance(2);
  const ReconstructionMetrics metrics = MeasureReconstruction(r);
  const std::vector<std::string> files =
      WriteReconstruction(args.output_options, r, metrics, args.output, &r.timings);
  progress.Advance();
  progress.Finish();

  std::printf("%s: %d face%s found%s; model %s (preset %s)\n", args.photo.c_str(),
              r.photo.face.face_count, r.photo.face.face_count == 1 ? "" : "s",
              r.photo.face.face_count > 1 ? ", used the largest" : "", r.model_path.c_str(),
              r.preset.name.c_str());
  std::printf(
      "hair: %zu strands, %lld points; silhouette IoU with the mask %.3f, 2D orientation "
      "error %.1f° (undirected) / %.1f° (directed); points inside the bust %.4f %%\n",
      r.hair.strands.size(), static_cast<long long>(r.hair.PointCount()),
      metrics.image.silhouette_iou, metrics.image.undirected_angle_deg,
      metrics.image.directed_angle_deg, 100 * metrics.points_inside_bust);
  std::printf(
      "defects: largest bare-scalp hole inside the hair %lld px front, %lld px back (at %d px); "
      "%lld of %lld upper-head strands rise > 2 cm above their root\n",
      static_cast<long long>(metrics.scalp_holes_front.largest),
      static_cast<long long>(metrics.scalp_holes_back.largest), r.photo.x.width,
      static_cast<long long>(metrics.standing.standing),
      static_cast<long long>(metrics.standing.upper_head_strands));
  std::printf("%s\n", DescribeCraniumFit(r.photo.cranium).c_str());
  for (const std::string& warning : r.photo.warnings) std::printf("warning: %s\n", warning.c_str());
  double total = 0;
  std::printf("time per stage:");
  for (const StageTime& t : r.timings) {
    std::printf(" %s %.2f s;", t.stage.c_str(), t.seconds);
    total += t.seconds;
  }
  std::printf(" total %.2f s\n", total);
  std::printf("wrote %zu files in %s:\n", files.size(), args.output.c_str());
  for (const std::string& f : files) std::printf("  %s\n", f.c_str());
  const std::string blender =
      BlenderCommand(args.output_options, args.output, BlenderImportScriptPath());
  if (!blender.empty()) std::printf("open in Blender (3.3 or newer):\n  %s\n", blender.c_str());
}

}  // namespace

void AddReconstructCommand(CLI::App& app) {
  auto args = std::make_shared<ReconstructArgs>();
  ReconstructOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "reconstruct",
      "Photo → 3D strand hair: face landmarks and alignment, hair mask, orientation maps X, the "
      "generator's orientation volume, strands grown and deformed to follow the photo. Writes "
      "strands (.data .hair .usda .ply), the bust they sit on (bust.obj), volume.npy, the maps, "
      "mask and previews, report.json, and prints the command that opens the hair in Blender.");
  cmd->add_option("photo", args->photo, "Portrait photo (JPEG or PNG)")->required();
  cmd->add_option("-o,--output", args->output,
                  "Output folder (created; nothing is left in it on "
                  "an error)")
      ->required();
  cmd->add_option("--model", o.model_path,
                  "Generator model file (default: the shipped models/hairgan-cpu.pt, or "
                  "$HAIRGAN_MODEL)");
  AddUserMaskOptions(cmd, &o.photo);
  AddCraniumFitOption(cmd, &o.photo);
  AddBustOption(cmd, &args->bust_obj);
  AddStrandFormatsOption(cmd, &args->formats);
  AddSynthesisOptions(cmd, &args->options.synthesis);
  AddForwardOptions(cmd, &args->options.forward);
  cmd->add_option("--points", o.synthesis.growth.points_per_strand,
                  "Points per strand (0 = keep the integration points)")
      ->capture_default_str();
  cmd->add_option("--seed", o.synthesis.growth.seed, "Random seed of the strand roots")
      ->capture_default_str();
  cmd->add_option("--preview-size", args->output_options.preview_size,
                  "Pixels per view of views.png (64-2048)")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->callback([args]() { RunReconstruct(*args); });
}

}  // namespace hairgan::cli
