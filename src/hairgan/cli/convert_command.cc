// hairgan convert IN OUT: strand file conversion, formats chosen by the extensions.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/strand_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/strand_io.h"

namespace hairgan::cli {

void AddConvertCommand(CLI::App& app) {
  struct Args {
    std::string in, out, lower_case_frame = "neuralhdhair";
    StrandWriteOptions write;
    bool ply_ascii = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a strand hair model between formats, chosen by the file extensions. Reads .data "
      "(USC-HairSalon) and .hair (cyHair, and the Hair-GANs/NeuralHDHair lab's \"hair\" and "
      "header-less variants); writes .data, .hair, .usda (USD BasisCurves), .ply (vertices + "
      "edges) and .obj (vertices + `l` segment lines). Points stay in model space (metres, y "
      "up, +z towards the camera). The output is written atomically: nothing is left behind on "
      "failure.");
  cmd->add_option("input", args->in, "Strand file to read (.data or .hair)")->required();
  cmd->add_option("output", args->out, "File to write (.data, .hair, .usda, .ply or .obj)")
      ->required();
  AddLowercaseHairFrameOption(cmd, &args->lower_case_frame);
  cmd->add_option("--usda-root-width", args->write.usda.root_width_m,
                  "USD: hair diameter at the root, metres, in (0, 0.01]")
      ->capture_default_str();
  cmd->add_option(
         "--usda-tip-width", args->write.usda.tip_width_m,
         "USD: hair diameter at the tip, metres, in (0, 0.01]; when it differs from the root "
         "width, widths are written per vertex")
      ->capture_default_str();
  cmd->add_flag("--obj-polylines", args->write.obj.polylines,
                "OBJ: one `l` polyline per strand instead of one two-index `l a b` line per "
                "segment (smaller; Blender 3.4's default OBJ importer reads only the first edge "
                "of such a line)");
  cmd->add_flag("--ply-ascii", args->ply_ascii, "PLY: write ASCII instead of binary little endian");
  cmd->callback([args]() {
    StrandReadOptions read;
    read.hair.lower_case_frame = LowerCaseHairFrameFromName(args->lower_case_frame);
    args->write.ply.binary = !args->ply_ascii;
    // Refuse an unknown output extension before spending time on reading.
    const std::vector<std::string> writable = WritableStrandExtensions();
    if (std::find(writable.begin(), writable.end(), FileExtension(args->out)) == writable.end()) {
      WriteHairModel(args->out, HairModel{});  // throws InvalidArgument listing the known formats
    }
    const HairModel model = ReadHairModel(args->in, read);
    WriteHairModel(args->out, model, args->write);
    std::printf("%s -> %s: %lld strands (%lld with at least 2 points), %lld points\n",
                args->in.c_str(), args->out.c_str(), static_cast<long long>(model.strands.size()),
                static_cast<long long>(model.NonEmptyStrandCount()),
                static_cast<long long>(model.PointCount()));
  });
}

}  // namespace hairgan::cli
