// hairgan evaluate-reconstruction: the whole pipeline after the photo stage (generator → strands)
// on the maps of dataset samples, measured in image space (DESIGN.md §10) and against Y.
#include <cstdio>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/cli/synthesis_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/pipeline/evaluate_reconstruction.h"

namespace hairgan::cli {

namespace {

struct EvaluateReconstructionArgs {
  EvaluateReconstructionOptions options;
  std::string json_path;
};

void RunEvaluateReconstruction(const EvaluateReconstructionArgs& args) {
  std::printf("%-28s %7s %7s %7s %9s %9s %8s %11s %8s\n", "sample", "sil.IoU", "prec", "recall",
              "undir(°)", "dir(°)", "vol.IoU", "hole f/b px", "standing");
  const ReconstructionEvaluation e =
      EvaluateReconstructions(args.options, [](const SampleReconstructionMetrics& s) {
        const ReconstructionMetrics& m = s.reconstruction;
        std::printf("%-28s %7.3f %7.3f %7.3f %9.2f %9.2f %8.3f %5lld/%-5lld %8lld\n", s.id.c_str(),
                    m.image.silhouette_iou, m.image.precision, m.image.recall,
                    m.image.undirected_angle_deg, m.image.directed_angle_deg, s.volume.iou,
                    static_cast<long long>(m.scalp_holes_front.largest),
                    static_cast<long long>(m.scalp_holes_back.largest),
                    static_cast<long long>(m.standing.standing));
      });
  std::printf("%-28s %7.3f %7.3f %7.3f %9.2f %9.2f %8.3f %5.0f/%-5.0f %7.2f%%\n", "mean",
              e.silhouette_iou, e.precision, e.recall, e.undirected_deg, e.directed_deg,
              e.volume_iou, e.scalp_hole_front_px, e.scalp_hole_back_px, 100 * e.standing_share);
  if (!args.json_path.empty()) {
    const std::string text = EvaluationJson(args.options, e).dump(2) + "\n";
    AtomicWrite(args.json_path, [&](std::ostream& o) { o << text; });
  }
}

}  // namespace

void AddEvaluateReconstructionCommand(CLI::App& app) {
  auto args = std::make_shared<EvaluateReconstructionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate-reconstruction",
      "The pipeline after the photo stage on dataset samples: their maps X → generator → strands "
      "(on the sample's posed bust), rendered and compared with X's mask and directions "
      "(silhouette IoU, 2D orientation error) and the volume with Y");
  EvaluateReconstructionOptions& o = args->options;
  cmd->add_option("--model", o.model_path, "Generator model file")->required();
  cmd->add_option("--data", o.data_dir, "Dataset folder (with manifest.json)")->required();
  cmd->add_option("--split", o.split, "train, val, test or all")->capture_default_str();
  cmd->add_option("--limit", o.limit,
                  "At most this many samples, spread evenly over the split (0 = all)")
      ->capture_default_str();
  cmd->add_flag(
      "--ground-truth", o.ground_truth,
      "Grow the strands from each sample's ground-truth volume Y instead of the "
      "generator's output: measures the synthesis alone (the model still sets the preset)");
  AddSynthesisOptions(cmd, &o.reconstruct.synthesis);
  AddForwardOptions(cmd, &o.reconstruct.forward);
  cmd->add_option("--json", args->json_path, "Also write the results as JSON to this file");
  cmd->callback([args]() { RunEvaluateReconstruction(*args); });
}

}  // namespace hairgan::cli
