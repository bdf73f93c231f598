// hairgan evaluate: volume metrics of a generator on a dataset split (DESIGN.md §10).
#include <torch/torch.h>

#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/forward_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/threads.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/train/loader.h"

namespace hairgan::cli {

namespace {

nlohmann::json MetricsJson(const VolumeMetrics& m) {
  return {{"iou", m.iou},
          {"precision", m.precision},
          {"recall", m.recall},
          {"directed_angle_deg", m.directed_angle_deg},
          {"undirected_angle_deg", m.undirected_angle_deg}};
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto data = std::make_shared<std::string>();
  auto split = std::make_shared<std::string>("test");
  auto json_path = std::make_shared<std::string>();
  auto limit = std::make_shared<int>(0);
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Volume metrics of a generator on a dataset split: occupancy IoU, precision, recall, mean "
      "directed and undirected angular error (degrees) per sample and on average");
  cmd->add_option("--model", *model, "Generator model file (model.pt from `hairgan train`)")
      ->required();
  cmd->add_option("--data", *data, "Dataset folder (with manifest.json)")->required();
  cmd->add_option("--split", *split, "train, val, test or all")->capture_default_str();
  cmd->add_option("--json", *json_path, "Also write the results as JSON to this file");
  cmd->add_option("--limit", *limit,
                  "Evaluate at most this many samples, spread evenly over the split (0 = all)")
      ->capture_default_str();
  auto forward = std::make_shared<net::FastForwardOptions>();
  AddForwardOptions(cmd, forward.get());
  cmd->callback([=]() {
    at::set_num_threads(ThreadCount());
    net::LoadedGenerator g = net::LoadGenerator(*model);
    const train::DatasetSource source(*data, *split, g.preset.name);
    const std::vector<int64_t> picked =
        EvenlySpacedIndices(source.size(), *limit > 0 ? *limit : source.size());
    const int64_t n = static_cast<int64_t>(picked.size());
    std::vector<VolumeMetrics> all;
    nlohmann::json per_sample = nlohmann::json::array();
    std::printf("%-28s %7s %9s %7s %9s %11s\n", "sample", "IoU", "precision", "recall", "angle(°)",
                "undirected");
    Progress progress("evaluate", n, true);
    torch::NoGradGuard no_grad;
    for (int64_t i : picked) {
      const train::Batch b = train::LoadBatch(source, {i}, 0);
      const torch::Tensor out = net::FastGeneratorForward(g.generator, b.maps, *forward);
      const Volume pred = net::VolumeFromTensor(out), truth = net::VolumeFromTensor(b.volumes);
      const VolumeMetrics m = CompareVolumes(pred, truth);
      all.push_back(m);
      std::printf("%-28s %7.4f %9.4f %7.4f %9.2f %11.2f\n", b.names[0].c_str(), m.iou, m.precision,
                  m.recall, m.directed_angle_deg, m.undirected_angle_deg);
      nlohmann::json j = MetricsJson(m);
      j["sample"] = b.names[0];
      per_sample.push_back(j);
    }
    const VolumeMetrics avg = AverageMetrics(all);
    std::printf("%-28s %7.4f %9.4f %7.4f %9.2f %11.2f\n", ("mean of " + std::to_string(n)).c_str(),
                avg.iou, avg.precision, avg.recall, avg.directed_angle_deg,
                avg.undirected_angle_deg);
    nlohmann::json result = {{"model", *model},
                             {"data", *data},
                             {"split", *split},
                             {"precision", forward->bfloat16 ? "bfloat16" : "float32"},
                             {"samples", n},
                             {"mean", MetricsJson(avg)},
                             {"per_sample", per_sample}};
    std::printf("%s\n", result["mean"].dump().c_str());
    if (!json_path->empty()) {
      AtomicWrite(*json_path, [&](std::ostream& out) { out << result.dump(1) << "\n"; });
    }
  });
}

}  // namespace hairgan::cli
