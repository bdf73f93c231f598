#include "hairgan/train/evaluate_generator.h"

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/net/model_file.h"
#include "hairgan/train/loader.h"

namespace hairgan::train {

namespace {

nlohmann::json MetricsJson(const VolumeMetrics& m) {
  return {{"iou", m.iou},
          {"precision", m.precision},
          {"recall", m.recall},
          {"directed_angle_deg", m.directed_angle_deg},
          {"undirected_angle_deg", m.undirected_angle_deg}};
}

}  // namespace

void EvaluateGeneratorOptions::Check() const {
  CheckArgument(split == "train" || split == "val" || split == "test" || split == "all",
                "evaluate: split '" + split + "' is not train, val, test or all");
  CheckArgument(limit >= 0, "evaluate: limit must be >= 0, got " + std::to_string(limit));
}

GeneratorEvaluation EvaluateGenerator(
    const EvaluateGeneratorOptions& options,
    const std::function<void(const SampleVolumeMetrics&)>& on_sample) {
  options.Check();
  at::set_num_threads(ThreadCount());
  net::LoadedGenerator g = net::LoadGenerator(options.model_path);
  const DatasetSource source(options.data_dir, options.split, g.preset.name);
  const std::vector<int64_t> picked =
      EvenlySpacedIndices(source.size(), options.limit > 0 ? options.limit : source.size());
  GeneratorEvaluation out;
  std::vector<VolumeMetrics> all;
  torch::NoGradGuard no_grad;
  for (int64_t i : picked) {
    const Batch b = LoadBatch(source, {i}, 0);
    const torch::Tensor y = net::FastGeneratorForward(g.generator, b.maps, options.forward);
    const SampleVolumeMetrics s{
        b.names[0], CompareVolumes(net::VolumeFromTensor(y), net::VolumeFromTensor(b.volumes))};
    all.push_back(s.metrics);
    out.samples.push_back(s);
    if (on_sample) on_sample(s);
  }
  out.mean = AverageMetrics(all);
  return out;
}

nlohmann::json GeneratorEvaluationJson(const EvaluateGeneratorOptions& options,
                                       const GeneratorEvaluation& e) {
  nlohmann::json per_sample = nlohmann::json::array();
  for (const SampleVolumeMetrics& s : e.samples) {
    nlohmann::json j = MetricsJson(s.metrics);
    j["sample"] = s.id;
    per_sample.push_back(j);
  }
  return {{"model", options.model_path},
          {"data", options.data_dir},
          {"split", options.split},
          {"precision", options.forward.bfloat16 ? "bfloat16" : "float32"},
          {"samples", static_cast<int64_t>(e.samples.size())},
          {"mean", MetricsJson(e.mean)},
          {"per_sample", per_sample}};
}

}  // namespace hairgan::train
