// The pipeline after the photo stage, measured on dataset samples (DESIGN.md §10): each sample's
// maps X → the generator (or its ground-truth Y) → strands on the sample's posed bust, rendered
// and compared with X's mask and directions, the volume compared with Y, and the defects of
// eval/hair_defects.h counted.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hairgan/eval/volume_metrics.h"
#include "hairgan/pipeline/reconstruct.h"

namespace hairgan {

struct EvaluateReconstructionOptions {
  std::string model_path;      // generator model file (also sets the preset with --ground-truth)
  std::string data_dir;        // dataset folder with manifest.json
  std::string split = "test";  // "train", "val", "test" or "all"
  int limit = 20;              // at most this many samples, spread evenly over the split; 0 = all
  bool ground_truth = false;   // grow the strands from Y instead of the generator's output
  ReconstructOptions reconstruct;  // synthesis and forward options (the photo options are unused)
  void Check() const;              // throws InvalidArgument naming the field
};

struct SampleReconstructionMetrics {
  std::string id;
  ReconstructionMetrics reconstruction;
  VolumeMetrics volume;  // the volume used (generator output or Y) against Y
};

struct ReconstructionEvaluation {
  std::vector<SampleReconstructionMetrics> samples;
  // Means over the samples.
  double silhouette_iou = 0, precision = 0, recall = 0;
  double undirected_deg = 0, directed_deg = 0, volume_iou = 0;
  double scalp_hole_front_px = 0, scalp_hole_back_px = 0;  // mean of the largest hole per sample
  int64_t worst_scalp_hole_back_px = 0;                    // the largest over all samples
  double standing_share = 0;  // standing / upper-head strands, over all samples together
};

// Evaluates the samples of `options.split`; `on_sample` (may be empty) is called after each.
// Throws the manifest's and model's errors, InvalidArgument when the dataset preset differs from
// the model's or the split has no sample.
ReconstructionEvaluation EvaluateReconstructions(
    const EvaluateReconstructionOptions& options,
    const std::function<void(const SampleReconstructionMetrics&)>& on_sample = {});

// The evaluation as JSON (`hairgan evaluate-reconstruction --json`):
//   {"model": PATH, "volume": "ground truth" | "generator", "data": DIR, "split": "test",
//    "samples": [{"id", "silhouette_iou", "silhouette_precision", "silhouette_recall",
//                 "orientation_error_undirected_deg", "orientation_error_directed_deg",
//                 "volume_iou", "points_inside_bust", "scalp_hole_front_px", "scalp_hole_back_px",
//                 "standing_strands", "upper_head_strands"}, ...],
//    "mean": {the means of ReconstructionEvaluation under the same names, plus
//             "worst_scalp_hole_back_px" and "standing_share"}}
nlohmann::json EvaluationJson(const EvaluateReconstructionOptions& options,
                              const ReconstructionEvaluation& evaluation);

}  // namespace hairgan
