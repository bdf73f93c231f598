// hairgan voxelize: strands → orientation volume Y (.npy, optionally .vdb and slice previews).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/npy.h"
#include "hairgan/dataset/volume_preview.h"
#include "hairgan/dataset/voxelize.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#if HAIRGAN_HAS_VDB
#include "hairgan/io/volume_vdb.h"
#endif

namespace hairgan::cli {

namespace {

struct VoxelizeArgs {
  std::string strands;
  std::string preset = "cpu";
  std::string output;
  std::string vdb;
  std::string preview;
  std::string bust_obj;  // "" = the procedural bust
  bool no_bust = false;
  bool int8 = false;
  VoxelizeOptions options;
};

void RunVoxelize(const VoxelizeArgs& args) {
  if (args.output.empty() && args.vdb.empty()) {
    throw InvalidArgument("voxelize: give -o OUT.npy and/or --vdb OUT.vdb");
  }
  if (!args.output.empty() && FileExtension(args.output) != ".npy") {
    throw InvalidArgument("voxelize: -o " + args.output + ": the output must end in .npy");
  }
#if !HAIRGAN_HAS_VDB
  if (!args.vdb.empty()) {
    throw InvalidArgument("voxelize: --vdb: this build has no OpenVDB (HAIRGAN_WITH_VISION=OFF)");
  }
#endif
  if (!args.vdb.empty() && FileExtension(args.vdb) != ".vdb") {
    throw InvalidArgument("voxelize: --vdb " + args.vdb + ": the file must end in .vdb");
  }
  args.options.Check();
  const VoxelGrid grid(GetPreset(args.preset));
  const HairModel hair = ReadHairModel(args.strands);
  std::unique_ptr<Bust> bust;
  if (!args.no_bust) bust = std::make_unique<Bust>(LoadBust(args.bust_obj));
  const auto start = std::chrono::steady_clock::now();
  VoxelizeStats stats;
  const Volume volume = VoxelizeStrands(args.options, hair, grid, bust.get(), &stats);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "voxelize: %s: %lld strands → %dx%dx%d (%s) in %.2f s: %lld occupied (%.2f %%): "
               "%lld splatted, %lld closed, %lld cavity, %lld in the bust excluded\n",
               args.strands.c_str(), static_cast<long long>(hair.NonEmptyStrandCount()),
               grid.depth(), grid.height(), grid.width(), args.preset.c_str(), seconds,
               static_cast<long long>(stats.occupied), 100.0 * stats.occupied / grid.VoxelCount(),
               static_cast<long long>(stats.splatted), static_cast<long long>(stats.closed),
               static_cast<long long>(stats.cavities), static_cast<long long>(stats.excluded));
  if (!args.output.empty()) WriteVolumeNpy(args.output, volume, args.int8);
#if HAIRGAN_HAS_VDB
  if (!args.vdb.empty()) WriteVolumeVdb(args.vdb, volume);
#endif
  if (!args.preview.empty()) {
    const int scale = std::max(1, 512 / grid.height());
    WritePng(args.preview + "_depth.png",
             OrientationSliceImage(volume, SliceAxis::kDepth, grid.depth() / 2, scale));
    WritePng(args.preview + "_column.png",
             OrientationSliceImage(volume, SliceAxis::kColumn, grid.width() / 2, scale));
    WritePng(args.preview + "_row.png",
             OrientationSliceImage(volume, SliceAxis::kRow, grid.height() / 3, scale));
  }
}

}  // namespace

void AddVoxelizeCommand(CLI::App& app) {
  auto args = std::make_shared<VoxelizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "voxelize",
      "Convert strands into an orientation volume Y [3, D, H, W]: the unit growth direction "
      "(root to tip, model-space x, y, z) in hair voxels, 0 elsewhere (DESIGN.md §3)");
  cmd->add_option("strands", args->strands, "Strand file (.data or .hair)")->required();
  cmd->add_option("--preset", args->preset,
                  "Grid size: paper (96x128x128), cpu (48x64x64), tiny (12x16x16)")
      ->default_val(args->preset);
  cmd->add_option("-o,--output", args->output,
                  "Output .npy, float32 [3, D, H, W] (int8 with --int8)");
  cmd->add_option("--vdb", args->vdb,
                  "Also write an OpenVDB file: Vec3s grid 'orientation' and float grid 'occupancy' "
                  "in model-space metres");
  cmd->add_flag("--int8", args->int8, "Store the .npy as int8, round(v * 127)");
  CLI::Option* bust = AddBustOption(cmd, &args->bust_obj);
  AddNoBustFlag(cmd, &args->no_bust, bust,
                "No bust: voxels inside the bust may hold hair (by default the inside of the bust "
                "stays empty)");
  cmd->add_option("--splat-radius", args->options.splat_radius,
                  "Kernel radius around each strand segment, m (raised to 0.9 voxel edges)")
      ->default_val(args->options.splat_radius);
  cmd->add_option("--closing-radius", args->options.closing_radius,
                  "Ball radius of the morphological closing that fills gaps between strands, m "
                  "(0 = off)")
      ->default_val(args->options.closing_radius);
  cmd->add_option("--fill-cavities", args->options.fill_cavities,
                  "Fill empty regions enclosed by hair (true/false)")
      ->default_val(args->options.fill_cavities);
  cmd->add_option("--smoothing-iterations", args->options.smoothing_iterations,
                  "Smoothing sweeps of the directions diffused into filled voxels")
      ->default_val(args->options.smoothing_iterations);
  cmd->add_option(
         "--merge-angle", args->options.merge_angle_deg,
         "Nearly straight runs of short segments (within this angle, degrees, of a chord of "
         "at most 1.5 voxels) are splatted as one; 0 = off")
      ->default_val(args->options.merge_angle_deg);
  cmd->add_option("--cancel-ratio", args->options.cancel_ratio,
                  "Voxels whose tangents cancel below this share of their weight take their "
                  "direction from neighbours, [0, 1)")
      ->default_val(args->options.cancel_ratio);
  cmd->add_option("--preview", args->preview,
                  "Write PREFIX_depth.png, PREFIX_column.png, PREFIX_row.png: middle slices, "
                  "RGB = (v + 1) / 2, black outside hair");
  cmd->callback([args]() { RunVoxelize(*args); });
}

}  // namespace hairgan::cli
