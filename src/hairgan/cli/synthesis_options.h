// Command-line options shared by the commands that synthesise strands from a network's volume and
// the photo's maps (reconstruct, evaluate-reconstruction).
#pragma once

#include <CLI/CLI.hpp>

#include "hairgan/synth/synthesize.h"

namespace hairgan::cli {

// --strands, --no-crown-cover, --no-image-warp, --unsigned-roots, --no-deform. `options` must
// outlive the parse (it lives in the command's shared arguments).
inline void AddSynthesisOptions(CLI::App* cmd, SynthesisOptions* options) {
  cmd->add_option("--strands", options->growth.strand_count, "Scalp roots to grow")
      ->capture_default_str();
  cmd->add_flag(
      "--no-crown-cover", [options](int64_t) { options->crown.enabled = false; },
      "Do not give hair to the scalp that hair surrounds but the volume leaves bare (a parting "
      "or whorl the network predicts weakly)");
  cmd->add_flag(
      "--no-image-warp", [options](int64_t) { options->image_warp.enabled = false; },
      "Do not blend the image orientation into the front of the volume's field");
  cmd->add_flag(
      "--unsigned-roots", [options](int64_t) { options->growth.root_sign_from_field = false; },
      "Start each strand the way that agrees with the scalp normal instead of the volume's own "
      "growth sign");
  cmd->add_flag(
      "--no-deform", [options](int64_t) { options->deform.enabled = false; },
      "Do not bend the visible strands towards the image orientation");
}

}  // namespace hairgan::cli
