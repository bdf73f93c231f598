// hairgan voxelize: strands → orientation volume Y (.npy, optionally .vdb and slice previews;
// dataset/voxelize_files.h).
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/dataset/voxelize_files.h"

namespace hairgan::cli {

namespace {

struct VoxelizeArgs {
  std::string strands;
  std::string bust_obj;  // "" = the procedural bust
  bool no_bust = false;
  VoxelizeFilesOptions options;
};

void RunVoxelize(const VoxelizeArgs& args) {
  args.options.Check();
  std::unique_ptr<Bust> bust;
  if (!args.no_bust) bust = std::make_unique<Bust>(LoadBust(args.bust_obj));
  const VoxelizedFile r = VoxelizeFile(args.options, args.strands, bust.get());
  const VoxelizeStats& stats = r.stats;
  const Volume& v = r.volume;
  std::fprintf(stderr,
               "voxelize: %s: %lld strands → %dx%dx%d (%s) in %.2f s: %lld occupied (%.2f %%): "
               "%lld splatted, %lld closed, %lld cavity, %lld in the bust excluded\n",
               args.strands.c_str(), static_cast<long long>(r.hair.NonEmptyStrandCount()), v.depth,
               v.height, v.width, args.options.preset.c_str(), r.seconds,
               static_cast<long long>(stats.occupied), 100.0 * stats.occupied / v.VoxelCount(),
               static_cast<long long>(stats.splatted), static_cast<long long>(stats.closed),
               static_cast<long long>(stats.cavities), static_cast<long long>(stats.excluded));
}

}  // namespace

void AddVoxelizeCommand(CLI::App& app) {
  auto args = std::make_shared<VoxelizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "voxelize",
      "Convert strands into an orientation volume Y [3, D, H, W]: the unit growth direction "
      "(root to tip, model-space x, y, z) in hair voxels, 0 elsewhere (DESIGN.md §3)");
  cmd->add_option("strands", args->strands, "Strand file (.data or .hair)")->required();
  cmd->add_option("--preset", args->options.preset,
                  "Grid size: paper (96x128x128), cpu (48x64x64), tiny (12x16x16)")
      ->default_val(args->options.preset);
  cmd->add_option("-o,--output", args->options.npy,
                  "Output .npy, float32 [3, D, H, W] (int8 with --int8)");
  cmd->add_option("--vdb", args->options.vdb,
                  "Also write an OpenVDB file: Vec3s grid 'orientation' and float grid 'occupancy' "
                  "in model-space metres");
  cmd->add_flag("--int8", args->options.int8, "Store the .npy as int8, round(v * 127)");
  CLI::Option* bust = AddBustOption(cmd, &args->bust_obj);
  AddNoBustFlag(cmd, &args->no_bust, bust,
                "No bust: voxels inside the bust may hold hair (by default the inside of the bust "
                "stays empty)");
  cmd->add_option("--splat-radius", args->options.voxelize.splat_radius,
                  "Kernel radius around each strand segment, m (raised to 0.9 voxel edges)")
      ->default_val(args->options.voxelize.splat_radius);
  cmd->add_option("--closing-radius", args->options.voxelize.closing_radius,
                  "Ball radius of the morphological closing that fills gaps between strands, m "
                  "(0 = off)")
      ->default_val(args->options.voxelize.closing_radius);
  cmd->add_option("--fill-cavities", args->options.voxelize.fill_cavities,
                  "Fill empty regions enclosed by hair (true/false)")
      ->default_val(args->options.voxelize.fill_cavities);
  cmd->add_option("--smoothing-iterations", args->options.voxelize.smoothing_iterations,
                  "Smoothing sweeps of the directions diffused into filled voxels")
      ->default_val(args->options.voxelize.smoothing_iterations);
  cmd->add_option(
         "--merge-angle", args->options.voxelize.merge_angle_deg,
         "Nearly straight runs of short segments (within this angle, degrees, of a chord of "
         "at most 1.5 voxels) are splatted as one; 0 = off")
      ->default_val(args->options.voxelize.merge_angle_deg);
  cmd->add_option("--cancel-ratio", args->options.voxelize.cancel_ratio,
                  "Voxels whose tangents cancel below this share of their weight take their "
                  "direction from neighbours, [0, 1)")
      ->default_val(args->options.voxelize.cancel_ratio);
  cmd->add_option("--preview", args->options.preview,
                  "Write PREFIX_depth.png, PREFIX_column.png, PREFIX_row.png: middle slices, "
                  "RGB = (v + 1) / 2, black outside hair");
  cmd->callback([args]() { RunVoxelize(*args); });
}

}  // namespace hairgan::cli
