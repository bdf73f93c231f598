// `hairgan render`: a contact sheet of a strand file seen from several sides.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/random.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"

namespace hairgan::cli {

namespace {

struct RenderCommandArgs {
  std::string input;
  std::string output;
  std::string views = "front,left,back,right";
  int size = 512;
  int64_t seed = -1;
  double hair_width = 1.0;
  bool no_bust = false;
  std::string bust_obj;
  int separator = 4;
  int columns = 0;
};

void RunRender(const RenderCommandArgs& args) {
  CheckArgument(FileExtension(args.output) == ".png",
                "--output must name a .png file, got '" + args.output + "'");
  const std::vector<View> views = ParseViews(args.views);
  RenderOptions options;
  if (args.seed >= 0) {
    Rng rng(static_cast<uint64_t>(args.seed));
    options = RandomRenderOptions(rng);
  }
  options.size = args.size;
  options.hair_width_px = args.hair_width;
  options.Check();
  const HairModel hair = ReadHairModel(args.input);

  TriangleMesh mesh;
  const TriangleMesh* bust_mesh = nullptr;
  if (!args.no_bust) {
    mesh = LoadBust(args.bust_obj).Mesh();
    bust_mesh = &mesh;
  }

  Progress progress("render", static_cast<int64_t>(views.size()));
  std::vector<Image> pictures;
  for (const View view : views) {
    pictures.push_back(RenderViews(options, hair, bust_mesh, {view}).front().color);
    progress.Advance();
  }
  progress.Finish();
  ContactSheetOptions sheet;
  sheet.columns = args.columns;
  sheet.separator_px = args.separator;
  WritePng(args.output, TileImages(pictures, sheet));
  std::printf("wrote %s: %zu view(s) of %lld strands, %d × %d px each\n", args.output.c_str(),
              views.size(), static_cast<long long>(hair.NonEmptyStrandCount()), args.size,
              args.size);
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderCommandArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a strand file (.data, .hair) from several sides on the bust and tile the views into "
      "one PNG (orthographic camera of the model box, DESIGN.md §2)");
  cmd->add_option("FILE", args->input, "Strand file to render (.data or .hair)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "Output contact sheet (.png)")->required();
  cmd->add_option("--views", args->views,
                  "Comma-separated views, left to right: front (the face), left (the subject's "
                  "left side), back, right (the subject's right side)")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Size S of each view in pixels (S × S), 1–32768")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed,
                  "Random appearance (hair colour, light, highlights, background) from this seed; "
                  "-1 = the fixed default look (brown hair, light from the upper left)")
      ->capture_default_str();
  cmd->add_option("--hair-width", args->hair_width,
                  "Strand width in pixels at S = 1024 (scaled for other sizes), (0, 16]")
      ->capture_default_str();
  CLI::Option* bust = AddBustOption(cmd, &args->bust_obj);
  AddRenamedOption(cmd, "--bust-obj", "--bust OBJ");
  AddNoBustFlag(cmd, &args->no_bust, bust, "Draw the hair alone (no bust, no occlusion by it)");
  cmd->add_option("--separator", args->separator, "Width of the white lines between views, px")
      ->capture_default_str();
  cmd->add_option("--columns", args->columns, "Views per row of the sheet (0 = all in one row)")
      ->capture_default_str();
  cmd->callback([args]() { RunRender(*args); });
}

}  // namespace hairgan::cli
