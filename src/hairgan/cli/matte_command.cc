// `hairgan matte PHOTO -o person.png`: the learned person matte of a photo alone
// (photo/person_matte.h), for inspection and timing.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/io/png.h"
#include "hairgan/photo/person_matte.h"
#include "hairgan/photo/read_photo.h"

namespace hairgan::cli {
namespace {

struct MatteArgs {
  std::string photo, output;
  PersonMatteOptions options;
  int repeats = 1;
};

void RunMatte(const MatteArgs& args) {
  CheckArgument(args.repeats >= 1 && args.repeats <= 100, "--repeats must be in [1, 100]");
  const Image photo = ReadPhoto(args.photo);
  Stopwatch stopwatch;
  LoadPersonMatteModel(args.options);
  const double load = stopwatch.Lap();
  PersonMatte matte;
  std::vector<double> seconds;
  for (int i = 0; i < args.repeats; ++i) {
    matte = ComputePersonMatte(args.options, photo);
    seconds.push_back(stopwatch.Lap());
  }
  std::sort(seconds.begin(), seconds.end());
  WritePng(args.output, matte.probability);
  double sum = 0;
  size_t person = 0;
  for (float p : matte.probability.pixels) {
    sum += p;
    person += p > 0.5f;
  }
  const size_t n = matte.probability.pixels.size();
  std::printf("%s: %dx%d, model %s\n", args.photo.c_str(), photo.width, photo.height,
              matte.model_path.c_str());
  std::printf("person (p > 0.5): %.1f %% of the photo, mean probability %.3f\n", 100.0 * person / n,
              sum / n);
  std::printf("model load %.3f s; matte %.4f s (median of %d, min %.4f, max %.4f)\n", load,
              seconds[seconds.size() / 2], args.repeats, seconds.front(), seconds.back());
  std::printf("wrote %s\n", args.output.c_str());
}

}  // namespace

void AddMatteCommand(CLI::App& app) {
  auto args = std::make_shared<MatteArgs>();
  CLI::App* cmd = app.add_subcommand(
      "matte",
      "Person matte of a photo (MediaPipe selfie segmentation, models/selfie.json): writes the "
      "person probability as a grey PNG of the photo's size (white = person)");
  cmd->add_option("photo", args->photo, "Photo (JPEG, PNG, ...)")->required();
  cmd->add_option("-o,--output", args->output, "Output PNG")->required();
  cmd->add_option("--model", args->options.model_path,
                  "The model's selfie.json (default: $HAIRGAN_PERSON_MATTE_MODEL, then models/)");
  cmd->add_option("--pad-value", args->options.pad_value,
                  "Grey of the letterbox border around a non-square photo, 0..1")
      ->default_val(PersonMatteOptions{}.pad_value);
  cmd->add_option("--matte-threads", args->options.threads,
                  "libtorch threads for the model; 0 = --threads (all cores by default)")
      ->default_val(PersonMatteOptions{}.threads);
  cmd->add_option("--repeats", args->repeats, "Run the matte N times and print the median time")
      ->default_val(1);
  cmd->callback([args]() { RunMatte(*args); });
}

}  // namespace hairgan::cli
