// `hairgan synthesize`: orientation volume → strand hair model (synth/synthesize_files.h).
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/cli/strand_options.h"
#include "hairgan/core/progress.h"
#include "hairgan/synth/synthesize_files.h"

namespace hairgan::cli {
namespace {

struct SynthesizeArgs {
  std::string volume, maps, output, bust_obj;
  std::string formats = "data,hair";
  bool quiet = false;
  SynthesisFilesOptions options;
};

void RunSynthesize(SynthesizeArgs& args) {
  args.options.strand_formats = ParseStrandFormats(args.formats);
  args.options.Check();
  const Bust bust = LoadBust(args.bust_obj);
  Progress progress(
      "synthesize",
      2 + (args.options.rough_shape ? 1 : 0) + (args.options.preview_size > 0 ? 1 : 0), args.quiet);
  const SynthesisResult result =
      SynthesizeFiles(args.options, args.volume, args.maps, bust, args.output, &progress);
  progress.Finish();
  if (args.quiet) return;
  const GrowthStats& s = result.stats;
  std::printf(
      "%s: %zu strands (%lld from %lld covered scalp roots, %lld fill strands joined, %lld "
      "free), %lld points\n",
      args.output.c_str(), result.hair.strands.size(), (long long)s.scalp_strands,
      (long long)s.roots_covered, (long long)s.fill_connected, (long long)s.fill_free,
      (long long)result.hair.PointCount());
  std::printf(
      "rough shape: %lld voxels (%lld island voxels removed, %lld hole voxels filled); "
      "uncovered %lld before fill, %lld after\n",
      (long long)result.shape.OccupiedCount(), (long long)result.shape.removed_island_voxels(),
      (long long)result.shape.filled_hole_voxels(), (long long)s.uncovered_before_fill,
      (long long)s.uncovered_after_fill);
  const CrownCoverStats& c = result.crown_stats;
  std::printf(
      "scalp cover: %lld of %lld probes covered by the volume; %lld enclosed, %lld on the "
      "hidden back and %lld seen under the photo's hair given hair\n",
      (long long)c.covered, (long long)c.probes, (long long)c.enclosed, (long long)c.back,
      (long long)c.seen);
  std::printf("time: shape %.2f s, field %.2f s, growth %.2f s\n", result.seconds_shape,
              result.seconds_field, result.seconds_growth);
}

}  // namespace

void AddSynthesizeCommand(CLI::App& app) {
  auto args = std::make_shared<SynthesizeArgs>();
  SynthesisOptions& o = args->options.synthesis;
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
  cmd->add_flag("--rough-shape", args->options.rough_shape,
                "Also write the rough shape as rough_shape.obj");
  cmd->add_option("--mesh-refinement", args->options.mesh_refinement,
                  "Rough-shape mesh lattice subdivision, 1-4")
      ->capture_default_str();
  cmd->add_option("--preview-size", args->options.preview_size,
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
