// Command-line options of the generator's inference forward, shared by the commands that run it
// (predict, evaluate, reconstruct, evaluate-reconstruction).
#pragma once

#include <CLI/CLI.hpp>

#include "hairgan/net/inference.h"

namespace hairgan::cli {

// --bf16. `options` must outlive the parse (it lives in the command's shared arguments).
inline void AddForwardOptions(CLI::App* cmd, net::FastForwardOptions* options) {
  cmd->add_flag(
      "--bf16", options->bfloat16,
      "Run the generator's 2D part in bfloat16 (about 2x faster on CPUs with AVX512-BF16; "
      "`hairgan evaluate --bf16` measures its accuracy cost)");
}

}  // namespace hairgan::cli
