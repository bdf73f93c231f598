// hairgan predict: the generator on one input X → orientation volume Y (.npy, optionally .vdb).
#include <torch/torch.h>

#include <cstdio>
#include <cstring>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/threads.h"
#include "hairgan/io/volume_npy.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/orient/lab_maps.h"
#if HAIRGAN_HAS_VDB
#include "hairgan/io/volume_vdb.h"
#endif

namespace hairgan::cli {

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
    const torch::Tensor out =
        net::FastGeneratorForward(g.generator, net::TensorFromMaps(x), *forward);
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
