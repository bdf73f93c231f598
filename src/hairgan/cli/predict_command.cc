// hairgan predict: the generator on one input X → orientation volume Y (.npy, optionally .vdb).
#include <torch/torch.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/threads.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/orient/lab_maps.h"
#if HAIRGAN_HAS_VDB
#include "hairgan/io/volume_vdb.h"
#endif

namespace hairgan::cli {

namespace fs = std::filesystem;

namespace {

// X from an x.npy (uint8 ÷ 255 or float32, [4, S, S]).
Maps ReadMapsNpy(const std::string& path) {
  const NpyArray a = ReadNpy(path);
  if (a.shape.size() != 3 || a.shape[0] != 4 || a.shape[1] != a.shape[2]) {
    throw FormatError(path, -1, "expected maps X of shape [4, S, S]");
  }
  if (a.type == NpyType::kInt8) throw FormatError(path, -1, "maps X must be uint8 or float32");
  Maps x(4, static_cast<int>(a.shape[1]), static_cast<int>(a.shape[2]));
  x.data = a.ToFloat(1.0f / 255.0f);
  return x;
}

// X from x.npy, an orient folder (x.npy) or a lab folder (Ori.png ...), at the model's size.
Maps ReadNetworkInput(const std::string& input, int size) {
  std::string npy = input;
  if (fs::is_directory(input)) {
    if (fs::exists(fs::path(input) / "Ori.png")) return ReadLabMaps(input, size);
    npy = (fs::path(input) / "x.npy").string();
    if (!fs::exists(npy)) {
      throw InvalidArgument(input +
                            ": no x.npy (a `hairgan orient` folder) and no Ori.png (a lab folder)");
    }
  }
  Maps x = ReadMapsNpy(npy);
  if (x.width != size) {
    throw InvalidArgument(npy + ": maps are " + std::to_string(x.width) + "², the model expects " +
                          std::to_string(size) + "² (recompute them at that size)");
  }
  return x;
}

}  // namespace

void AddPredictCommand(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto vdb = std::make_shared<std::string>();
  auto int8 = std::make_shared<bool>(false);
  auto forward = std::make_shared<net::FastForwardOptions>();
  CLI::App* cmd = app.add_subcommand(
      "predict",
      "Run a generator on the maps X of one image: x.npy ([4, S, S], uint8 or float32), a folder "
      "written by `hairgan orient` (x.npy), or a lab folder (Ori.png, Conf.png, Depth.png, resized "
      "to the model's size). Writes the orientation volume Y [3, D, H, W] as .npy (and .vdb).");
  cmd->add_option("--model", *model, "Generator model file (its preset is stored in it)")
      ->required();
  cmd->add_option("--input", *input, "x.npy, an orient folder or a lab folder")->required();
  cmd->add_option("-o,--output", *output, "Output volume .npy")->required();
  cmd->add_option("--vdb", *vdb, "Also write an OpenVDB file (orientation + occupancy grids)");
  cmd->add_flag("--int8", *int8, "Store the .npy as int8 (× 127) instead of float32");
  AddForwardOptions(cmd, forward.get());
  cmd->callback([=]() {
    CheckArgument(FileExtension(*output) == ".npy",
                  "-o " + *output + ": the file must end in .npy");
#if !HAIRGAN_HAS_VDB
    CheckArgument(vdb->empty(), "--vdb: this build has no OpenVDB");
#endif
    at::set_num_threads(ThreadCount());
    net::LoadedGenerator g = net::LoadGenerator(*model);
    const Maps x = ReadNetworkInput(*input, g.preset.image_size);
    torch::NoGradGuard no_grad;
    const torch::Tensor in =
        torch::from_blob(const_cast<float*>(x.data.data()), {1, 4, x.height, x.width}).clone();
    const torch::Tensor out = net::FastGeneratorForward(g.generator, in, *forward);
    const Volume y = net::VolumeFromTensor(out);
    WriteVolumeNpy(*output, y, *int8);
    int64_t occupied = 0;
    for (int d = 0; d < y.depth; ++d)
      for (int h = 0; h < y.height; ++h)
        for (int w = 0; w < y.width; ++w) occupied += y.Occupied(d, h, w);
    std::printf("%s: [3, %d, %d, %d], %lld occupied voxels (%.1f %%)\n", output->c_str(), y.depth,
                y.height, y.width, static_cast<long long>(occupied),
                100.0 * occupied / y.VoxelCount());
#if HAIRGAN_HAS_VDB
    if (!vdb->empty()) {
      WriteVolumeVdb(*vdb, y);
      std::printf("%s\n", vdb->c_str());
    }
#endif
  });
}

}  // namespace hairgan::cli
