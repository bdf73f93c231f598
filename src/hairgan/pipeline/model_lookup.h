// Which generator `hairgan reconstruct` runs: the shipped default model and loading a model file.
#pragma once

#include <string>
#include <vector>

#include "hairgan/net/model_file.h"

namespace hairgan {

// Where the shipped default model models/hairgan-cpu.pt is looked for, first existing wins: the
// search order of core/shipped_files.h ($HAIRGAN_MODEL; models/ above the executable's folder,
// build/hairgan → models/; the source tree's; the install prefix's share/hairgan/). Returns the
// first candidate when none exists (so the error names it).
std::string DefaultModelPath();
std::vector<std::string> DefaultModelCandidates();

// The generator of `path`; throws InvalidArgument "model file not found: PATH" when it is missing
// (the message tells how to pass --model), else LoadGenerator's errors.
net::LoadedGenerator LoadModelForReconstruction(const std::string& path);

}  // namespace hairgan
