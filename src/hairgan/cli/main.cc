// hairgan: one portrait photo → a 3D strand hair model (Hair-GANs). See README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/memory.h"
#include "hairgan/core/threads.h"

int main(int argc, char** argv) {
  hairgan::TuneAllocatorForLargeBuffers(argv);
  CLI::App app{"hairgan: recover a 3D strand hair model from a single portrait photo (Hair-GANs)"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "Worker threads (0 = all cores)")->default_val(0);
  app.parse_complete_callback([&]() { hairgan::SetThreadCount(threads); });
  hairgan::cli::AddVersionCommand(app);
#if HAIRGAN_COMMAND_CONVERT
  hairgan::cli::AddConvertCommand(app);
#endif
#if HAIRGAN_COMMAND_INFO
  hairgan::cli::AddInfoCommand(app);
#endif
#if HAIRGAN_COMMAND_RENDER
  hairgan::cli::AddRenderCommand(app);
#endif
#if HAIRGAN_COMMAND_VIEW
  hairgan::cli::AddViewCommand(app);
#endif
#if HAIRGAN_COMMAND_ORIENT
  hairgan::cli::AddOrientCommand(app);
#endif
#if HAIRGAN_COMMAND_MODEL_INFO
  hairgan::cli::AddModelInfoCommand(app);
#endif
#if HAIRGAN_COMMAND_TRAIN
  hairgan::cli::AddTrainCommand(app);
#endif
#if HAIRGAN_COMMAND_EVALUATE
  hairgan::cli::AddEvaluateCommand(app);
#endif
#if HAIRGAN_COMMAND_BUST
  hairgan::cli::AddBustCommand(app);
#endif
#if HAIRGAN_COMMAND_VOXELIZE
  hairgan::cli::AddVoxelizeCommand(app);
#endif
#if HAIRGAN_COMMAND_HAIRSTYLES
  hairgan::cli::AddHairstylesCommand(app);
#endif
#if HAIRGAN_COMMAND_SYNTHESIZE
  hairgan::cli::AddSynthesizeCommand(app);
#endif
#if HAIRGAN_COMMAND_DATASET
  hairgan::cli::AddDatasetCommand(app);
#endif
#if HAIRGAN_COMMAND_PREDICT
  hairgan::cli::AddPredictCommand(app);
#endif
#if HAIRGAN_COMMAND_PHOTO
  hairgan::cli::AddPhotoCommand(app);
#endif
#if HAIRGAN_COMMAND_MATTE
  hairgan::cli::AddMatteCommand(app);
#endif
#if HAIRGAN_COMMAND_RECONSTRUCT
  hairgan::cli::AddReconstructCommand(app);
#endif
#if HAIRGAN_COMMAND_EVALUATE_RECONSTRUCTION
  hairgan::cli::AddEvaluateReconstructionCommand(app);
#endif
#if HAIRGAN_COMMAND_EVALUATE_MASKS
  hairgan::cli::AddEvaluateMasksCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const hairgan::Error& e) {
    std::fprintf(stderr, "hairgan: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hairgan: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
