// Command-line options shared by the commands that synthesise strands from a network's volume and
// the photo's maps (reconstruct, evaluate-reconstruction).
#pragma once

#include <CLI/CLI.hpp>

#include "hairgan/synth/synthesize.h"

namespace hairgan::cli {

// --strands, --no-crown-cover, --no-back-cover, --no-seen-cover, --root-emergence, --no-image-warp,
// --unsigned-roots, --no-deform, --no-fit, --no-fill, --no-trim, --trim-tolerance. `options` must
// outlive the parse (it lives in the command's shared arguments).
inline void AddSynthesisOptions(CLI::App* cmd, SynthesisOptions* options) {
  cmd->add_option("--strands", options->growth.strand_count, "Scalp roots to grow")
      ->capture_default_str();
  cmd->add_flag(
      "--no-crown-cover", [options](int64_t) { options->crown.enabled = false; },
      "Do not give hair to the scalp that hair surrounds but the volume leaves bare (a parting "
      "or whorl the network predicts weakly)");
  cmd->add_flag(
      "--no-back-cover", [options](int64_t) { options->crown.cover_back = false; },
      "Leave the back of the head, which the photo does not show, as the volume has it (by "
      "default it gets hair when the volume covers the top of the head)");
  cmd->add_flag(
      "--no-seen-cover", [options](int64_t) { options->crown.cover_seen = false; },
      "Leave the scalp that the photo shows under its hair (temples, the front of the top) as "
      "the volume has it (by default it gets hair along the photo's direction)");
  cmd->add_option("--root-emergence", options->growth.root_emergence_degrees,
                  "Angle between a strand and the scalp where it emerges, degrees (0, 90]; 90 = "
                  "along the scalp normal")
      ->capture_default_str();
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
  cmd->add_flag(
      "--no-fit", [options](int64_t) { options->fit.enabled = false; },
      "Do not grow the hair's outline out to where the photo's hair mask reaches");
  cmd->add_flag(
      "--no-fill", [options](int64_t) { options->fill.enabled = false; },
      "Do not add strands along the photo's orientation where its hair mask is left bare (a "
      "fringe the volume lacks)");
  cmd->add_flag(
      "--no-trim", [options](int64_t) { options->trim.enabled = false; },
      "Do not cut strands where the front view shows them outside the photo's hair mask");
  cmd->add_option("--trim-tolerance", options->trim.tolerance_px,
                  "Pixels (at S) the hair mask is grown by before strands are cut at it, 0-64")
      ->capture_default_str();
}

}  // namespace hairgan::cli
