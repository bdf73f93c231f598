// `hairgan synthesize`: orientation volume → strand hair model (synth/synthesize.h).
#include <cstdio>
#include <filesystem>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/cli/strand_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/progress.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/render/views.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan::cli {
namespace {

struct SynthesizeArgs {
  std::string volume, maps, output, bust_obj;
  std::string formats = "data,hair";
  bool rough_shape = false;
  int mesh_refinement = 1;
  int preview_size = 512;
  bool quiet = false;
  SynthesisOptions options;
};

void RunSynthesize(const SynthesizeArgs& args) {
  namespace fs = std::filesystem;
  args.options.Check();
  const std::vector<std::string> formats = ParseStrandFormats(args.formats);
  const Volume volume = ReadVolumeNpy(args.volume);
  CheckOrientationVolume(volume, args.volume);
  Maps maps;
  if (!args.maps.empty()) maps = ReadOrientationPngs(args.maps);
  const Bust bust = LoadBust(args.bust_obj);
  MakeDirectories(args.output);

  Progress progress("synthesize", 2 + (args.rough_shape ? 1 : 0) + (args.preview_size > 0 ? 1 : 0),
                    args.quiet);
  const SynthesisResult result =
      SynthesizeHair(args.options, volume, bust, args.maps.empty() ? nullptr : &maps, args.volume);
  progress.Advance();
  CheckArgument(
      !result.hair.strands.empty(),
      args.volume + ": the rough shape covers no part of the scalp: no strand could grow");
  for (const std::string& ext : formats)
    WriteHairModel((fs::path(args.output) / ("hair" + ext)).string(), result.hair);
  progress.Advance();
  if (args.rough_shape) {
    WriteMesh((fs::path(args.output) / "rough_shape.obj").string(),
              MeshRoughShape(result.shape, args.mesh_refinement));
    progress.Advance();
  }
  if (args.preview_size > 0) {
    RenderOptions render;
    render.size = args.preview_size;
    const std::vector<View> views = {View::kFront, View::kLeft, View::kBack};
    const char* names[] = {"front", "side", "back"};
    const std::vector<RenderResult> pictures = RenderViews(render, result.hair, &bust, views);
    for (size_t i = 0; i < pictures.size(); ++i)
      WritePng((fs::path(args.output) / (std::string("preview_") + names[i] + ".png")).string(),
               pictures[i].color);
    progress.Advance();
  }
  progress.Finish();
  const GrowthStats& s = result.stats;
  if (!args.quiet) {
    std::printf(
        "%s: %zu strands (%lld from %lld covered scalp roots, %lld fill strands joined, %lld "
        "free), "
        "%lld points\n",
        args.output.c_str(), result.hair.strands.size(), (long long)s.scalp_strands,
        (long long)s.roots_covered, (long long)s.fill_connected, (long long)s.fill_free,
        (long long)result.hair.PointCount());
    std::printf(
        "rough shape: %lld voxels (%lld island voxels removed, %lld hole voxels filled); "
        "uncovered %lld before fill, %lld after\n",
        (long long)result.shape.OccupiedCount(), (long long)result.shape.removed_island_voxels(),
        (long long)result.shape.filled_hole_voxels(), (long long)s.uncovered_before_fill,
        (long long)s.uncovered_after_fill);
    std::printf("time: shape %.2f s, field %.2f s, growth %.2f s\n", result.seconds_shape,
                result.seconds_field, result.seconds_growth);
  }
}

}  // namespace

void AddSynthesizeCommand(CLI::App& app) {
  auto args = std::make_shared<SynthesizeArgs>();
  SynthesisOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand("synthesize",
                                     "Turn an orientation volume [3, D, H, W] (.npy) into strands: "
                                     "rough shape, smoothed field, growth from the scalp");
  cmd->add_option("--volume", args->volume,
                  "Orientation volume .npy, float32 or int8/127, shape [3, D, H, W]")
      ->required();
  cmd->add_option("--maps", args->maps,
                  "Folder with the orientation maps Ori.png + Conf.png (as `hairgan orient` or the "
                  "lab data write them) to warp the front field");
  cmd->add_option("-o,--output", args->output, "Output folder (created)")->required();
  AddBustOption(cmd, &args->bust_obj);
  AddStrandFormatsOption(cmd, &args->formats);
  cmd->add_flag("--rough-shape", args->rough_shape,
                "Also write the rough shape as rough_shape.obj");
  cmd->add_option("--mesh-refinement", args->mesh_refinement,
                  "Rough-shape mesh lattice subdivision, 1-4")
      ->capture_default_str();
  cmd->add_option("--preview-size", args->preview_size,
                  "Size in pixels of preview_{front,side,back}.png; 0 = none")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress or summary");
  // Growth.
  cmd->add_option("--strands", o.growth.strand_count,
                  "Scalp roots to grow (strands before filling)")
      ->capture_default_str();
  cmd->add_option("--points", o.growth.points_per_strand,
                  "Resample every strand to this many points; 0 = keep the integration points")
      ->default_val(100);
  cmd->add_option("--step", o.growth.step, "Integration step, m; 0 = half a voxel")
      ->capture_default_str();
  cmd->add_option("--integrator", o.growth.integrator, "2 (RK2) or 4 (RK4)")->capture_default_str();
  cmd->add_option("--max-length", o.growth.max_length, "Longest strand, m")->capture_default_str();
  cmd->add_option("--min-length", o.growth.min_length, "Shorter strands are dropped, m")
      ->capture_default_str();
  cmd->add_option("--max-bend", o.growth.max_bend_degrees,
                  "Largest turn per step before a strand stops, degrees")
      ->capture_default_str();
  cmd->add_option("--root-blend", o.growth.root_blend_length,
                  "Scalp normal → field blend length at the root, m")
      ->capture_default_str();
  cmd->add_option("--bust-margin", o.growth.bust_margin, "Distance kept from the bust, m")
      ->capture_default_str();
  cmd->add_option("--fill-fraction", o.growth.fill_fraction,
                  "Extra strands filling uncovered hair, at most this fraction of --strands")
      ->capture_default_str();
  cmd->add_flag(
      "--unsigned-roots", [g = &o.growth](int64_t) { g->root_sign_from_field = false; },
      "Start each strand the way that agrees with the scalp normal instead of the volume's own "
      "growth sign");
  cmd->add_flag("--keep-free-strands", o.growth.keep_free_strands,
                "Keep fill strands that could not be joined to a scalp strand (their roots are not "
                "on the scalp)");
  cmd->add_option("--seed", o.growth.seed, "Random seed (roots, fill order)")
      ->capture_default_str();
  // Shape and field.
  cmd->add_option("--shape-smoothing", o.rough_shape.smoothing_voxels,
                  "Rough-shape smoothing sigma, voxels")
      ->capture_default_str();
  cmd->add_option("--min-island", o.rough_shape.min_island_volume,
                  "Hair islands below this volume are removed, m^3")
      ->capture_default_str();
  cmd->add_option("--max-hole", o.rough_shape.max_hole_volume,
                  "Enclosed holes up to this volume are filled, m^3")
      ->capture_default_str();
  cmd->add_option("--field-smoothing", o.field.smoothing_iterations,
                  "Sign-aligned field smoothing passes")
      ->capture_default_str();
  cmd->add_option("--tangent-band", o.field.tangent_band,
                  "Depth below the rough surface where the field is made tangent, m")
      ->capture_default_str();
  cmd->add_option("--warp-depth", o.image_warp.depth,
                  "With --maps: depth of the front layer taking the image direction, m")
      ->capture_default_str();
  cmd->add_option("--warp-strength", o.image_warp.strength,
                  "With --maps: blend weight of the image direction at full confidence, 0-1")
      ->capture_default_str();
  cmd->callback([args]() { RunSynthesize(*args); });
}

}  // namespace hairgan::cli
