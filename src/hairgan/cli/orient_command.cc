// `hairgan orient IMAGE --mask MASK -o DIR`: orientation maps of a picture
// (orient/orient_picture.h, DESIGN.md §7).
#include <cstdio>
#include <string>
#include <vector>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/orient_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/progress.h"
#include "hairgan/orient/orient_picture.h"

namespace hairgan::cli {
namespace {

struct OrientArgs {
  OrientPictureFiles files;
  std::string output;
  OrientPictureOptions options;
  std::string feedback = "variance";
  bool quiet = false;
};

void RunOrient(OrientArgs& args) {
  CheckArgument(args.feedback == "variance" || args.feedback == "confidence",
                "--feedback must be 'variance' or 'confidence', got '" + args.feedback + "'");
  args.options.orient.feedback = args.feedback == "variance" ? OrientOptions::Feedback::kVariance
                                                             : OrientOptions::Feedback::kConfidence;
  args.options.Check();
  Progress progress("orient", 4, args.quiet);
  const OrientedPicture r = OrientPicture(args.options, args.files, &progress);
  const std::vector<std::string> names = WriteOrientedPicture(args.output, r);
  progress.Advance();
  progress.Finish();
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  std::printf("orient: %dx%d, %lld hair pixels, mean confidence %.3f; wrote %s/{%s}\n", r.width,
              r.height, static_cast<long long>(r.hair_pixels), r.mean_confidence,
              args.output.c_str(), list.c_str());
}

}  // namespace

void AddOrientCommand(CLI::App& app) {
  auto args = std::make_shared<OrientArgs>();
  CLI::App* cmd = app.add_subcommand(
      "orient",
      "2D hair orientation and confidence of a picture (Gabor filter bank, DESIGN.md 7) -> the "
      "network input X in the lab layout (Ori.png R=(dx+1)/2 G=(dy+1)/2 with y up, Conf.png), "
      "colour views (hue = direction, value = confidence) and x.npy (uint8 [4, H, W])");
  cmd->add_option("image", args->files.image,
                  "Input picture (any format OpenCV reads; RGB -> luminance)")
      ->required();
  cmd->add_option("--mask", args->files.mask, "Hair mask picture, same size (grey > 127 = hair)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output folder (created if needed)")->required();
  cmd->add_option("--reference", args->files.reference,
                  "Reference growth directions, same size, encoded like Ori.png (R=(dx+1)/2, "
                  "G=(dy+1)/2, y up; R=G=0: none). Default: hair grows down (0,-1)");
  cmd->add_option("--depth", args->files.depth,
                  "Bust depth picture (grey, 0..255 -> X channel 3; also written as Depth.png). "
                  "Default: channel 3 = 0");
  cmd->add_option("--iterations", args->options.orient.iterations,
                  "Estimation iterations with confidence feedback (1..10)")
      ->capture_default_str();
  cmd->add_option("--orientations", args->options.orient.orientations,
                  "Gabor orientations over [0, 180 deg) (4..1024)")
      ->capture_default_str();
  cmd->add_option("--kernel-size", args->options.orient.kernel_size,
                  "Gabor kernel size, pixels (odd)")
      ->capture_default_str();
  cmd->add_option("--sigma-x", args->options.orient.sigma_x,
                  "Gabor sigma across the stripes, pixels")
      ->capture_default_str();
  cmd->add_option("--sigma-y", args->options.orient.sigma_y,
                  "Gabor sigma along the stripes, pixels")
      ->capture_default_str();
  cmd->add_option("--wavelength", args->options.orient.wavelength, "Gabor wavelength, pixels")
      ->capture_default_str();
  cmd->add_option("--dog-fine", args->options.orient.dog_sigma_fine, "DoG fine sigma, pixels")
      ->capture_default_str();
  cmd->add_option("--dog-coarse", args->options.orient.dog_sigma_coarse, "DoG coarse sigma, pixels")
      ->capture_default_str();
  cmd->add_option("--confidence-low", args->options.orient.confidence_low,
                  "Confidence clamp: C = (V - low)/(high - low), low in [0, 1)")
      ->capture_default_str();
  cmd->add_option("--confidence-high", args->options.orient.confidence_high,
                  "Confidence clamp upper end, (low, 1]")
      ->capture_default_str();
  cmd->add_option("--feedback", args->feedback,
                  "What the next iteration filters: 'variance' (normalised V before the clamp) or "
                  "'confidence' (clamped C, the authors' choice)")
      ->capture_default_str();
  AddOrientMethodOptions(cmd, &args->options.orient, "--iterations 1", "");
  cmd->add_flag("--keep-best-iteration", args->options.orient.keep_best_iteration,
                "Keep per pixel the iteration with the highest confidence (default: the last)");
  cmd->add_option("--min-confidence", args->options.diffuse.min_confidence,
                  "Hair pixels below this confidence get their direction by diffusion, [0, 1]")
      ->capture_default_str();
  cmd->add_option("--sweeps", args->options.diffuse.sweeps_per_level,
                  "Diffusion relaxation sweeps per pyramid level")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->callback([args]() { RunOrient(*args); });
}

}  // namespace hairgan::cli
