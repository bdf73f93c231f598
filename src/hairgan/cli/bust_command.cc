// `hairgan bust`: export the bust (mesh, landmarks, depth map).
#include <cstdio>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/types.h"
#include "hairgan/io/png.h"

namespace hairgan::cli {

namespace {

struct BustCommandOptions {
  std::string output;     // OBJ path of the mesh ("" = no mesh)
  std::string from;       // OBJ bust to load instead of the procedural one
  std::string landmarks;  // text file: 68 lines "index x y z"
  std::string depth_map;  // PNG, 8-bit grey
  int size = 1024;        // depth map size S
  BustOptions bust;
};

void RunBust(const BustCommandOptions& o) {
  CheckArgument(!o.output.empty() || !o.landmarks.empty() || !o.depth_map.empty(),
                "bust: nothing to do; give -o, --landmarks and/or --depth-map");
  const Bust bust = o.from.empty() ? Bust::Procedural(o.bust) : Bust::FromObj(o.from);
  if (!o.output.empty()) {
    CheckArgument(FileExtension(o.output) == ".obj",
                  "bust: -o must name a .obj file, got '" + o.output + "'");
    const TriangleMesh mesh = bust.Mesh();
    WriteMeshObj(o.output, mesh);
    std::printf("wrote %s (%zu vertices, %zu triangles)\n", o.output.c_str(), mesh.vertices.size(),
                mesh.faces.size());
  }
  if (!o.landmarks.empty()) {
    const auto landmarks = bust.Landmarks();
    AtomicWrite(o.landmarks, [&](std::ostream& out) {
      out << "# hairgan bust landmarks, dlib 68-point order: index x y z (model space, m)\n";
      char line[96];
      for (size_t i = 0; i < landmarks.size(); ++i) {
        std::snprintf(line, sizeof(line), "%zu %.6f %.6f %.6f\n", i, landmarks[i].x(),
                      landmarks[i].y(), landmarks[i].z());
        out << line;
      }
    });
    std::printf("wrote %s (68 landmarks)\n", o.landmarks.c_str());
  }
  if (!o.depth_map.empty()) {
    CheckArgument(FileExtension(o.depth_map) == ".png",
                  "bust: --depth-map must name a .png file, got '" + o.depth_map + "'");
    const std::vector<float> depth = BustDepthMap(bust, o.size);
    Image image(o.size, o.size, 1);
    image.pixels = depth;
    WritePng(o.depth_map, image);
    std::printf("wrote %s (%d x %d bust depth, DESIGN.md section 3 channel 3)\n",
                o.depth_map.c_str(), o.size, o.size);
  }
}

}  // namespace

void AddBustCommand(CLI::App& app) {
  auto options = std::make_shared<BustCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bust",
      "Export the bust (head, neck, shoulders) as an OBJ mesh, its 68 dlib-order landmarks "
      "and its depth map");
  cmd->add_option("-o,--output", options->output,
                  "Mesh output (.obj; model space, metres, y up, CCW faces seen from outside)");
  cmd->add_option("--from", options->from,
                  "Load this bust OBJ (model space) instead of the procedural bust");
  cmd->add_option("--landmarks", options->landmarks,
                  "Landmark output: text, 68 lines 'index x y z' (metres, dlib order)");
  cmd->add_option("--depth-map", options->depth_map,
                  "Depth map output (.png, grey: (z - z_min) / D_box, 0 outside the bust)");
  cmd->add_option("--size", options->size, "Depth map size S in pixels (S x S)")
      ->default_val(1024)
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--mesh-resolution", options->bust.mesh_resolution,
                  "Edge length of the procedural mesh in metres, [0.001, 0.02]")
      ->default_val(BustOptions{}.mesh_resolution);
  cmd->callback([options]() { RunBust(*options); });
}

}  // namespace hairgan::cli
