// Where hairgan finds the files it ships beside the code (the default generator, the person matte
// model, the Blender import script): one search order for all of them.
//
// Candidates for a file at `relative` (e.g. "models/hairgan-cpu.pt"), first existing wins:
//   1. the environment variable `env_var`, when given and set to a non-empty value (used as is);
//   2. `relative` under the folder above the executable's folder (build/hairgan → the checkout's
//      models/, scripts/);
//   3. `relative` under the source tree (compiled in: HAIRGAN_SOURCE_DIR);
//   4. `relative` under the install prefix's share/hairgan/ (compiled in: HAIRGAN_INSTALL_DATADIR).
// Built-in candidates are lexically normalised paths.
#pragma once

#include <string>
#include <vector>

namespace hairgan {

std::vector<std::string> ShippedFileCandidates(const std::string& relative,
                                               const std::string& env_var = "");

// The first candidate that is a regular file; "" when none is.
std::string FindShippedFile(const std::vector<std::string>& candidates);

// The folder of the running executable (from /proc/self/exe); "" when it cannot be read.
std::string ExecutableFolder();

}  // namespace hairgan
