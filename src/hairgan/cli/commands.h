// The `hairgan` command: one file per subcommand (STYLE.md, after COLMAP).
//
// Each AddXxxCommand registers a CLI11 subcommand whose flags map one to one onto the fields of the
// stage's options struct, and whose callback calls the tested library function. Callbacks throw
// hairgan::Error on failure; main() prints the message and exits 1 (2 for a usage error).
// A command is built only when the layers it needs are (cli/CMakeLists.txt, hairgan_command).
#pragma once

#include <CLI/CLI.hpp>

namespace hairgan::cli {

void AddVersionCommand(CLI::App& app);
void AddConvertCommand(CLI::App& app);
void AddInfoCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddViewCommand(CLI::App& app);
void AddOrientCommand(CLI::App& app);
void AddModelInfoCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddBustCommand(CLI::App& app);
void AddVoxelizeCommand(CLI::App& app);
void AddHairstylesCommand(CLI::App& app);
void AddSynthesizeCommand(CLI::App& app);
void AddDatasetCommand(CLI::App& app);
void AddPredictCommand(CLI::App& app);
void AddPhotoCommand(CLI::App& app);
void AddMatteCommand(CLI::App& app);
void AddReconstructCommand(CLI::App& app);
void AddEvaluateReconstructionCommand(CLI::App& app);
void AddEvaluateMasksCommand(CLI::App& app);

}  // namespace hairgan::cli
