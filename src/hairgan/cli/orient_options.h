// Command-line options of the orientation method, shared by the commands that compute orientation
// maps (orient, photo, dataset).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "hairgan/orient/orientation.h"

namespace hairgan::cli {

// --quadrature and --mask-fill: the two choices of the orientation method that a dataset records
// in its recipe (OrientRecipe) and that a photo must repeat to look like the training
// data. `iterations_hint` names the command's iteration flags ("--iterations 1"); `note`, appended
// to both helps, says what the command does with them. `options` must outlive the parse (it lives
// in the command's shared arguments).
inline void AddOrientMethodOptions(CLI::App* cmd, OrientOptions* options,
                                   const std::string& iterations_hint, const std::string& note) {
  const std::string tail = note.empty() ? "" : ". " + note;
  cmd->add_flag("--quadrature", options->quadrature,
                "Phase-invariant Gabor energy sqrt(even^2 + odd^2) instead of max(0, even): no "
                "stripes between strands; use with " +
                    iterations_hint + " (off: the authors' method)" + tail);
  cmd->add_option("--mask-fill", options->mask_fill_sigma,
                  "Replace the pixels outside the hair mask by the hair's local mean (Gaussian of "
                  "this sigma, pixels) before orienting, so the hair's outline gives no response; "
                  "0 = off (the authors' method)" +
                      tail)
      ->capture_default_str();
}

}  // namespace hairgan::cli
