// Command-line options of the photo stage shared by the commands that read photos (photo,
// reconstruct): a user's hair mask, the cranium fit.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "hairgan/photo/photo_to_maps.h"

namespace hairgan::cli {

// --mask and --mask-space. `options` must outlive the parse (it lives in the command's shared
// arguments).
inline void AddUserMaskOptions(CLI::App* cmd, PhotoOptions* options) {
  cmd->add_option("--mask", options->mask_path,
                  "Hair mask PNG replacing the automatic one (white = hair): painted over the "
                  "photo (the photo's size), or an edited mask.png of an earlier run (the aligned "
                  "S x S image); see --mask-space");
  cmd->add_option_function<std::string>(
         "--mask-space",
         [options](const std::string& name) { options->mask_space = ParseMaskSpace(name); },
         "Space of --mask: photo (the photo's pixels), aligned (mask.png's S x S model-space "
         "image), or auto: aligned when the file is a mask.png hairgan wrote, else photo when it "
         "has the photo's size, else aligned when it is S x S. Give 'aligned' for an edited "
         "mask.png whose editor dropped hairgan's mark and whose photo is S x S itself")
      ->check(CLI::IsMember({"auto", "photo", "aligned"}))
      ->default_str("auto");
}

// --no-cranium-fit.
inline void AddCraniumFitOption(CLI::App* cmd, PhotoOptions* options) {
  const CraniumFitOptions defaults;
  char help[320];
  std::snprintf(help, sizeof(help),
                "Keep the bust's cranium as wide as the USC head's; by default it is narrowed "
                "(down to %.2f of it) where the head in the photo, hair included, leaves less than "
                "%.0f mm of hair beside it above the ears, so that short hair there is not trimmed "
                "away",
                defaults.min_scale, 1000 * defaults.hair_m);
  cmd->add_flag_function(
      "--no-cranium-fit", [options](int64_t) { options->cranium.enabled = false; }, help);
}

}  // namespace hairgan::cli
