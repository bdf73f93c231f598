// hairgan evaluate-masks: the automatic hair mask against reference masks, per photo and on
// average (photo/evaluate_masks.h; the development set of tests/data/hair_masks/README.md).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/core/file_util.h"
#include "hairgan/photo/evaluate_masks.h"

namespace hairgan::cli {

namespace {

struct EvaluateMasksArgs {
  std::string photos, masks, json_path;
  EvaluateMasksOptions options;
};

void RunEvaluateMasks(const EvaluateMasksArgs& args) {
  const MaskEvaluationSummary s = EvaluateMasks(args.options, args.photos, args.masks);
  std::printf("%-24s %7s %7s %7s %8s %8s %8s\n", "photo", "IoU", "prec", "recall", "time(s)",
              "mask(s)", "matte(s)");
  nlohmann::json rows = nlohmann::json::array();
  for (const MaskEvaluation& e : s.photos) {
    const std::string name = std::filesystem::path(e.photo_path).filename().string();
    nlohmann::json row = {{"photo", e.photo_path},
                          {"reference", e.reference_path},
                          {"width", e.width},
                          {"height", e.height},
                          {"evaluated", e.evaluated}};
    if (e.evaluated) {
      std::printf("%-24s %7.3f %7.3f %7.3f %8.2f %8.2f %8.3f\n", name.c_str(), e.metrics.iou,
                  e.metrics.precision, e.metrics.recall, e.seconds, e.mask_seconds,
                  e.matte_seconds);
      for (const std::string& warning : e.warnings)
        std::printf("%-24s   warning: %s\n", "", warning.c_str());
      row.update({{"iou", e.metrics.iou},
                  {"precision", e.metrics.precision},
                  {"recall", e.metrics.recall},
                  {"reference_pixels", e.metrics.reference_pixels},
                  {"predicted_pixels", e.metrics.predicted_pixels},
                  {"seconds", e.seconds},
                  {"mask_seconds", e.mask_seconds},
                  {"matte_seconds", e.matte_seconds},
                  {"warnings", e.warnings},
                  {"face_count", e.face_count}});
    } else {
      std::printf("%-24s not evaluated: %s\n", name.c_str(), e.error.c_str());
      row["error"] = e.error;
    }
    rows.push_back(row);
  }
  std::printf("%-24s %7.3f %7.3f %7.3f %8.2f %8.2f   (%d of %zu photos; min IoU %.3f)\n", "mean",
              s.mean_iou, s.mean_precision, s.mean_recall, s.mean_seconds, s.mean_mask_seconds,
              s.evaluated, s.photos.size(), s.min_iou);
  if (!s.without_reference.empty())
    std::printf("%zu photo(s) without a reference skipped\n", s.without_reference.size());
  if (!args.json_path.empty()) {
    const nlohmann::json out = {{"photos_dir", args.photos},
                                {"masks_dir", args.masks},
                                {"preset", args.options.photo.preset},
                                {"photos", rows},
                                {"without_reference", s.without_reference},
                                {"mean",
                                 {{"evaluated", s.evaluated},
                                  {"iou", s.mean_iou},
                                  {"precision", s.mean_precision},
                                  {"recall", s.mean_recall},
                                  {"min_iou", s.min_iou},
                                  {"seconds", s.mean_seconds},
                                  {"mask_seconds", s.mean_mask_seconds}}}};
    AtomicWrite(args.json_path, [&](std::ostream& o) { o << out.dump(2) << "\n"; });
  }
}

}  // namespace

void AddEvaluateMasksCommand(CLI::App& app) {
  auto args = std::make_shared<EvaluateMasksArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate-masks",
      "The automatic hair mask of every photo in --photos that has a reference in --masks "
      "(NAME.json polygons or a photo-sized NAME.png, > 127 = hair), compared in photo pixels: "
      "IoU, precision, recall and seconds per photo and on average. Photos without a usable face "
      "get a row saying so");
  cmd->add_option("--photos", args->photos, "Folder of photos (jpg, png, ...)")->required();
  cmd->add_option("--masks", args->masks, "Folder of reference masks, matched by file stem")
      ->required();
  cmd->add_option("--preset", args->options.photo.preset,
                  "Size preset of the aligned image the mask is made in: paper (1024), cpu "
                  "(512), tiny (128)")
      ->default_val("cpu");
  cmd->add_option("--predictor", args->options.photo.face.predictor_path,
                  "dlib 68-landmark shape predictor file")
      ->default_val(FaceOptions{}.predictor_path);
  cmd->add_option("--upsample", args->options.photo.face.upsample,
                  "Face detector up-sampling steps, 0..2 (each finds faces half as large)")
      ->default_val(FaceOptions{}.upsample);
  cmd->add_option("--json", args->json_path, "Also write the results as JSON to this file");
  cmd->add_option("--overlays", args->options.overlay_dir,
                  "Also write DIR/NAME.png per photo: agreed hair green, extra red, missed blue");
  cmd->callback([args]() { RunEvaluateMasks(*args); });
}

}  // namespace hairgan::cli
