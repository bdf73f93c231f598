// `hairgan evaluate` as one call: the volume metrics (eval/volume_metrics.h, DESIGN.md §10) of a
// generator on the samples of a dataset split: each sample's X through the generator
// (net/inference.h FastGeneratorForward), the predicted Y compared with the sample's Y.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hairgan/eval/volume_metrics.h"
#include "hairgan/net/inference.h"

namespace hairgan::train {

struct EvaluateGeneratorOptions {
  std::string model_path;      // generator model file (its preset must be the dataset's)
  std::string data_dir;        // dataset folder with manifest.json
  std::string split = "test";  // "train", "val", "test" or "all"
  int limit = 0;               // at most this many samples, spread evenly over the split; 0 = all
  net::FastForwardOptions forward;  // how the generator runs (e.g. bfloat16)
  void Check() const;               // throws InvalidArgument naming the field
};

struct SampleVolumeMetrics {
  std::string id;  // the sample's id
  VolumeMetrics metrics;
};

struct GeneratorEvaluation {
  std::vector<SampleVolumeMetrics> samples;  // in manifest order
  VolumeMetrics mean;                        // AverageMetrics over the samples
};

// Evaluates the samples EvenlySpacedIndices(split size, limit) of the split; `on_sample` (may be
// empty) is called after each. Throws the model's and manifest's errors, InvalidArgument when the
// split is empty or the dataset's preset is not the model's.
GeneratorEvaluation EvaluateGenerator(
    const EvaluateGeneratorOptions& options,
    const std::function<void(const SampleVolumeMetrics&)>& on_sample = {});

// The evaluation as JSON (`hairgan evaluate --json`):
//   {"model": PATH, "data": DIR, "split": "test", "precision": "float32" | "bfloat16",
//    "samples": N, "mean": METRICS, "per_sample": [METRICS + {"sample": ID}, ...]}
// with METRICS = {"iou", "precision", "recall", "directed_angle_deg", "undirected_angle_deg"}.
nlohmann::json GeneratorEvaluationJson(const EvaluateGeneratorOptions& options,
                                       const GeneratorEvaluation& evaluation);

}  // namespace hairgan::train
