// `hairgan photo PHOTO -o DIR`: the photo → X stage alone (photo/, paper §6.1), for inspection:
// the files of photo/photo_files.h (the aligned photo, the hair mask, editable and accepted back
// with --mask, an overlay preview, X as .npy).
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/bust_options.h"
#include "hairgan/cli/commands.h"
#include "hairgan/cli/orient_options.h"
#include "hairgan/cli/photo_options.h"
#include "hairgan/photo/photo_files.h"
#include "hairgan/photo/photo_to_maps.h"

namespace hairgan::cli {
namespace {

struct PhotoArgs {
  std::string photo, output, bust_obj;
  PhotoOptions options;
};

void RunPhoto(const PhotoArgs& args) {
  const Bust bust = LoadBust(args.bust_obj);
  const PhotoResult r = PhotoToMaps(args.options, args.photo, bust);
  const std::vector<std::string> names = WritePhotoFiles(args.output, r);
  const int s = r.aligned.width;
  std::printf(
      "%s: %d face(s), largest %.0f px wide; head rotation x %.1f° y %.1f° z %.1f°%s; "
      "landmark rms %.1f mm\n",
      args.photo.c_str(), r.face.face_count, r.face.box.Width(), r.alignment.pose.angle_x_deg,
      r.alignment.pose.angle_y_deg, r.alignment.pose.angle_z_deg,
      r.alignment.clamped ? " (clamped)" : "", 1000 * r.alignment.landmark_rms_m);
  size_t hair = 0;
  for (uint8_t m : r.mask) hair += m != 0;
  const std::string source =
      r.mask_from_file ? std::string("from file, ") + MaskSpaceName(r.mask_space) + " space"
                       : "automatic";
  std::printf("hair mask: %.1f %% of the %dx%d image (%s)\n", 100.0 * hair / r.mask.size(), s, s,
              source.c_str());
  std::printf("%s\n", DescribeCraniumFit(r.cranium).c_str());
  for (const std::string& warning : r.warnings) std::printf("warning: %s\n", warning.c_str());
  double total = 0;
  for (const auto& [stage, seconds] : r.timings) {
    std::printf("  %-10s %7.3f s\n", stage.c_str(), seconds);
    total += seconds;
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  std::printf("  %-10s %7.3f s\nwrote %s/{%s}\n", "total", total, args.output.c_str(),
              list.c_str());
}

}  // namespace

void AddPhotoCommand(CLI::App& app) {
  auto args = std::make_shared<PhotoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "photo",
      "Photo -> network input X: face landmarks, alignment to the bust, hair mask, orientation "
      "maps. Writes DIR/aligned.png (model-space S x S), mask.png, person.png (person matte), "
      "overlay.png (directions over the hair; green = detected landmarks, red = bust "
      "landmarks), seeds.png (automatic mask's GrabCut seeds: black background, white hair, "
      "greys probable) and x.npy [4,S,S] uint8 (X x 255)");
  cmd->add_option("photo", args->photo, "Portrait photo (JPEG, PNG, ...)")->required();
  cmd->add_option("-o,--output", args->output, "Output folder")->required();
  cmd->add_option("--preset", args->options.preset, "Size preset: paper (1024), cpu (512), tiny")
      ->default_val("cpu");
  AddUserMaskOptions(cmd, &args->options);
  AddCraniumFitOption(cmd, &args->options);
  AddBustOption(cmd, &args->bust_obj);
  cmd->add_option("--predictor", args->options.face.predictor_path,
                  "dlib 68-landmark shape predictor file")
      ->default_val(FaceOptions{}.predictor_path);
  cmd->add_option("--upsample", args->options.face.upsample,
                  "Face detector up-sampling steps, 0..2 (each finds faces half as large)")
      ->default_val(0);
  cmd->add_option("--orient-iterations", args->options.orient.iterations,
                  "Orientation iterations with confidence feedback, 1..10")
      ->default_val(OrientOptions{}.iterations);
  AddOrientMethodOptions(cmd, &args->options.orient, "--orient-iterations 1",
                         "Give what the model's training data used (hairgan dataset --quadrature, "
                         "--mask-fill; reconstruct reads it from the model)");
  cmd->add_option("--grabcut-size", args->options.mask.work_size,
                  "Resolution of the automatic mask's GrabCut, pixels, 64..1024")
      ->default_val(HairMaskOptions{}.work_size);
  cmd->callback([args]() { RunPhoto(*args); });
}

}  // namespace hairgan::cli
