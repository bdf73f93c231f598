// `hairgan view`: an interactive 3D page (one self-contained HTML file) of a strand file.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/viewer/viewer.h"

namespace hairgan::cli {

namespace {

struct ViewCommandArgs {
  std::string input;
  std::string output;
  std::string bust_obj;
  bool no_bust = false;
  std::string photo;
  std::vector<float> hair_color;
  std::string title;
};

void RunView(const ViewCommandArgs& args) {
  CheckArgument(FileExtension(args.output) == ".html",
                "--output must name a .html file, got '" + args.output + "'");
  ViewerOptions options;
  const std::string name = std::filesystem::path(args.input).filename().string();
  options.title = args.title.empty() ? "hairgan: " + name : args.title;
  options.source = name;
  options.photo_path = args.photo;
  if (!args.hair_color.empty()) {
    CheckArgument(args.hair_color.size() == 3, "--hair-color takes R,G,B");
    options.hair_color = {args.hair_color[0], args.hair_color[1], args.hair_color[2]};
  }
  options.Check();
  const HairModel hair = ReadHairModel(args.input);
  TriangleMesh mesh;
  if (!args.no_bust) {
    mesh = args.bust_obj.empty() ? Bust::Procedural().Mesh() : ReadMeshObj(args.bust_obj);
  }
  const ViewerPageInfo info =
      WriteViewerPage(options, hair, args.no_bust ? nullptr : &mesh, args.output);
  std::printf("wrote %s: %lld strands, %lld points%s%s, %.1f MB\n", args.output.c_str(),
              static_cast<long long>(info.strands), static_cast<long long>(info.points),
              info.bust_faces ? ", bust" : "", info.photo ? ", photo" : "", info.bytes / 1e6);
}

}  // namespace

void AddViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewCommandArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write an interactive 3D page of a strand file: one self-contained HTML file (WebGL2) that "
      "opens offline in a browser; orbit, zoom, pan, bust and photo toggles, strand density");
  cmd->add_option("STRANDS", args->input, "Strand file (.data or .hair)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "Output page (.html)")->required();
  CLI::Option* bust = AddBustOption(cmd, &args->bust_obj)->check(CLI::ExistingFile);
  AddNoBustFlag(cmd, &args->no_bust, bust, "No bust (nothing hides the hair)");
  cmd->add_option("--photo", args->photo,
                  "Backdrop photo (PNG or JPEG, square, in the model-box camera: the aligned.png "
                  "of `hairgan photo` or `hairgan reconstruct`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--hair-color", args->hair_color,
                  "Hair colour R,G,B in sRGB [0, 1] (default: brown 0.36,0.23,0.14)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--title", args->title, "Page title (default: hairgan: FILE)");
  cmd->callback([args]() { RunView(*args); });
}

}  // namespace hairgan::cli
