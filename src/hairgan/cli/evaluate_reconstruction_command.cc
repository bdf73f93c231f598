// hairgan evaluate-reconstruction: the whole pipeline after the photo stage (generator → strands)
// on the maps of dataset samples, measured in image space (DESIGN.md §10) and against Y.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/cli/synthesis_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/pipeline/reconstruct.h"

namespace hairgan::cli {

namespace {

struct EvaluateReconstructionArgs {
  std::string model, data, split = "test", json_path;
  int limit = 20;
  bool ground_truth = false;
  ReconstructOptions options;
};

void RunEvaluateReconstruction(const EvaluateReconstructionArgs& args) {
  const net::LoadedGenerator g = LoadModelForReconstruction(args.model);
  const DatasetManifest manifest = ReadManifest(args.data);
  CheckArgument(manifest.preset == g.preset.name, args.data + ": dataset preset " +
                                                      manifest.preset +
                                                      " differs from the model's " + g.preset.name);
  std::vector<SampleRecord> records;
  for (const SampleRecord& r : manifest.samples)
    if (args.split == "all" || r.split == args.split) records.push_back(r);
  CheckArgument(!records.empty(), args.data + ": no sample in split '" + args.split + "'");
  if (args.limit > 0 && static_cast<int>(records.size()) > args.limit) {
    std::vector<SampleRecord> spread;
    for (int64_t i : EvenlySpacedIndices(static_cast<int64_t>(records.size()), args.limit))
      spread.push_back(records[i]);
    records = std::move(spread);
  }
  const Bust bust = Bust::Procedural();
  std::printf("%-28s %7s %7s %7s %9s %9s %8s\n", "sample", "sil.IoU", "prec", "recall", "undir(°)",
              "dir(°)", "vol.IoU");
  nlohmann::json per_sample = nlohmann::json::array();
  double sums[6] = {0, 0, 0, 0, 0, 0};
  Progress progress("evaluate-reconstruction", static_cast<int64_t>(records.size()), true);
  for (const SampleRecord& record : records) {
    PhotoResult photo =
        PhotoResultFromSample(ReadSampleX(args.data, record), record.rotation_deg, bust);
    Volume y = ReadSampleY(args.data, record);
    const Reconstruction r =
        args.ground_truth ? ReconstructFromVolume(args.options, std::move(photo), y, g.preset)
                          : ReconstructFromMaps(args.options, std::move(photo), g);
    const ReconstructionMetrics m = MeasureReconstruction(r);
    const VolumeMetrics v = CompareVolumes(r.volume, y);
    std::printf("%-28s %7.3f %7.3f %7.3f %9.2f %9.2f %8.3f\n", record.id.c_str(),
                m.image.silhouette_iou, m.image.precision, m.image.recall,
                m.image.undirected_angle_deg, m.image.directed_angle_deg, v.iou);
    const double values[6] = {
        m.image.silhouette_iou,       m.image.precision,          m.image.recall,
        m.image.undirected_angle_deg, m.image.directed_angle_deg, v.iou};
    for (int k = 0; k < 6; ++k) sums[k] += values[k];
    per_sample.push_back({{"id", record.id},
                          {"silhouette_iou", values[0]},
                          {"silhouette_precision", values[1]},
                          {"silhouette_recall", values[2]},
                          {"orientation_error_undirected_deg", values[3]},
                          {"orientation_error_directed_deg", values[4]},
                          {"volume_iou", values[5]},
                          {"points_inside_bust", m.points_inside_bust}});
    progress.Advance();
  }
  const double n = static_cast<double>(records.size());
  std::printf("%-28s %7.3f %7.3f %7.3f %9.2f %9.2f %8.3f\n", "mean", sums[0] / n, sums[1] / n,
              sums[2] / n, sums[3] / n, sums[4] / n, sums[5] / n);
  if (!args.json_path.empty()) {
    const nlohmann::json out = {{"model", args.model},
                                {"volume", args.ground_truth ? "ground truth" : "generator"},
                                {"data", args.data},
                                {"split", args.split},
                                {"samples", per_sample},
                                {"mean",
                                 {{"silhouette_iou", sums[0] / n},
                                  {"silhouette_precision", sums[1] / n},
                                  {"silhouette_recall", sums[2] / n},
                                  {"orientation_error_undirected_deg", sums[3] / n},
                                  {"orientation_error_directed_deg", sums[4] / n},
                                  {"volume_iou", sums[5] / n}}}};
    AtomicWrite(args.json_path, [&](std::ostream& o) { o << out.dump(2) << "\n"; });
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
  cmd->add_option("--model", args->model, "Generator model file")->required();
  cmd->add_option("--data", args->data, "Dataset folder (with manifest.json)")->required();
  cmd->add_option("--split", args->split, "train, val, test or all")->capture_default_str();
  cmd->add_option("--limit", args->limit,
                  "At most this many samples, spread evenly over the split (0 = all)")
      ->capture_default_str();
  cmd->add_flag(
      "--ground-truth", args->ground_truth,
      "Grow the strands from each sample's ground-truth volume Y instead of the "
      "generator's output: measures the synthesis alone (the model still sets the preset)");
  AddSynthesisOptions(cmd, &args->options.synthesis);
  AddForwardOptions(cmd, &args->options.forward);
  cmd->add_option("--json", args->json_path, "Also write the results as JSON to this file");
  cmd->callback([args]() { RunEvaluateReconstruction(*args); });
}

}  // namespace hairgan::cli
