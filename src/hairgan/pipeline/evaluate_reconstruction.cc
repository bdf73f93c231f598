#include "hairgan/pipeline/evaluate_reconstruction.h"

#include <algorithm>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/pipeline/reconstruction_output.h"

namespace hairgan {

void EvaluateReconstructionOptions::Check() const {
  CheckArgument(split == "train" || split == "val" || split == "test" || split == "all",
                "evaluate-reconstruction: split '" + split + "' is not train, val, test or all");
  CheckArgument(limit >= 0, "evaluate-reconstruction: limit must be >= 0");
  reconstruct.synthesis.Check();
}

ReconstructionEvaluation EvaluateReconstructions(
    const EvaluateReconstructionOptions& options,
    const std::function<void(const SampleReconstructionMetrics&)>& on_sample) {
  options.Check();
  const net::LoadedGenerator g = LoadModelForReconstruction(options.model_path);
  const DatasetManifest manifest = ReadManifest(options.data_dir);
  CheckArgument(manifest.preset == g.preset.name, options.data_dir + ": dataset preset " +
                                                      manifest.preset +
                                                      " differs from the model's " + g.preset.name);
  std::vector<SampleRecord> records;
  for (const SampleRecord& r : manifest.samples)
    if (options.split == "all" || r.split == options.split) records.push_back(r);
  CheckArgument(!records.empty(),
                options.data_dir + ": no sample in split '" + options.split + "'");
  if (options.limit > 0 && static_cast<int>(records.size()) > options.limit) {
    std::vector<SampleRecord> spread;
    for (int64_t i : EvenlySpacedIndices(static_cast<int64_t>(records.size()), options.limit))
      spread.push_back(records[i]);
    records = std::move(spread);
  }
  const Bust bust = Bust::Procedural();
  ReconstructionEvaluation out;
  int64_t standing = 0, upper = 0;
  for (const SampleRecord& record : records) {
    PhotoResult photo =
        PhotoResultFromSample(ReadSampleX(options.data_dir, record), record.rotation_deg, bust);
    Volume y = ReadSampleY(options.data_dir, record);
    const Reconstruction r =
        options.ground_truth
            ? ReconstructFromVolume(options.reconstruct, std::move(photo), y, g.preset)
            : ReconstructFromMaps(options.reconstruct, std::move(photo), g);
    SampleReconstructionMetrics s{record.id, MeasureReconstruction(r), CompareVolumes(r.volume, y)};
    const ReconstructionMetrics& m = s.reconstruction;
    out.silhouette_iou += m.image.silhouette_iou;
    out.precision += m.image.precision;
    out.recall += m.image.recall;
    out.undirected_deg += m.image.undirected_angle_deg;
    out.directed_deg += m.image.directed_angle_deg;
    out.volume_iou += s.volume.iou;
    out.scalp_hole_front_px += static_cast<double>(m.scalp_holes_front.largest);
    out.scalp_hole_back_px += static_cast<double>(m.scalp_holes_back.largest);
    out.worst_scalp_hole_back_px =
        std::max(out.worst_scalp_hole_back_px, m.scalp_holes_back.largest);
    standing += m.standing.standing;
    upper += m.standing.upper_head_strands;
    if (on_sample) on_sample(s);
    out.samples.push_back(std::move(s));
  }
  const double n = static_cast<double>(out.samples.size());
  for (double* mean :
       {&out.silhouette_iou, &out.precision, &out.recall, &out.undirected_deg, &out.directed_deg,
        &out.volume_iou, &out.scalp_hole_front_px, &out.scalp_hole_back_px})
    *mean /= n;
  out.standing_share = upper ? double(standing) / upper : 0.0;
  return out;
}

namespace {

// The metrics of report.json plus the sample's id and volume IoU (nlohmann::json keeps keys
// sorted, so the text is as before).
nlohmann::json SampleJson(const SampleReconstructionMetrics& s) {
  nlohmann::json j = MetricsJson(s.reconstruction);
  j["id"] = s.id;
  j["volume_iou"] = s.volume.iou;
  return j;
}

}  // namespace

nlohmann::json EvaluationJson(const EvaluateReconstructionOptions& options,
                              const ReconstructionEvaluation& e) {
  nlohmann::json samples = nlohmann::json::array();
  for (const SampleReconstructionMetrics& s : e.samples) samples.push_back(SampleJson(s));
  return {{"model", options.model_path},
          {"volume", options.ground_truth ? "ground truth" : "generator"},
          {"data", options.data_dir},
          {"split", options.split},
          {"samples", samples},
          {"mean",
           {{"silhouette_iou", e.silhouette_iou},
            {"silhouette_precision", e.precision},
            {"silhouette_recall", e.recall},
            {"orientation_error_undirected_deg", e.undirected_deg},
            {"orientation_error_directed_deg", e.directed_deg},
            {"volume_iou", e.volume_iou},
            {"scalp_hole_front_px", e.scalp_hole_front_px},
            {"scalp_hole_back_px", e.scalp_hole_back_px},
            {"worst_scalp_hole_back_px", e.worst_scalp_hole_back_px},
            {"standing_share", e.standing_share}}}};
}

}  // namespace hairgan
