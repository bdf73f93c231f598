// hairgan evaluate: volume metrics of a generator on a dataset split (DESIGN.md §10;
// train/evaluate_generator.h).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/train/evaluate_generator.h"

namespace hairgan::cli {

void AddEvaluateCommand(CLI::App& app) {
  auto o = std::make_shared<train::EvaluateGeneratorOptions>();
  auto json_path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Volume metrics of a generator on a dataset split: occupancy IoU, precision, recall, mean "
      "directed and undirected angular error (degrees) per sample and on average");
  cmd->add_option("--model", o->model_path, "Generator model file (model.pt from `hairgan train`)")
      ->required();
  cmd->add_option("--data", o->data_dir, "Dataset folder (with manifest.json)")->required();
  cmd->add_option("--split", o->split, "train, val, test or all")->capture_default_str();
  cmd->add_option("--json", *json_path, "Also write the results as JSON to this file");
  cmd->add_option("--limit", o->limit,
                  "Evaluate at most this many samples, spread evenly over the split (0 = all)")
      ->capture_default_str();
  AddForwardOptions(cmd, &o->forward);
  cmd->callback([o, json_path]() {
    std::printf("%-28s %7s %9s %7s %9s %11s\n", "sample", "IoU", "precision", "recall", "angle(°)",
                "undirected");
    const auto row = [](const std::string& name, const VolumeMetrics& m) {
      std::printf("%-28s %7.4f %9.4f %7.4f %9.2f %11.2f\n", name.c_str(), m.iou, m.precision,
                  m.recall, m.directed_angle_deg, m.undirected_angle_deg);
    };
    const train::GeneratorEvaluation e = train::EvaluateGenerator(
        *o, [&](const train::SampleVolumeMetrics& s) { row(s.id, s.metrics); });
    row("mean of " + std::to_string(e.samples.size()), e.mean);
    const nlohmann::json result = train::GeneratorEvaluationJson(*o, e);
    std::printf("%s\n", result["mean"].dump().c_str());
    if (!json_path->empty()) {
      AtomicWrite(*json_path, [&](std::ostream& out) { out << result.dump(1) << "\n"; });
    }
  });
}

}  // namespace hairgan::cli
