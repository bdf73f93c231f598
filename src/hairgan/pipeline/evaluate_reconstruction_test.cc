#include "hairgan/pipeline/evaluate_reconstruction.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/dataset/pairs.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/net/model_file.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

// A two-sample tiny dataset (a bob and a shoulder-length cut, unposed) and an untrained tiny
// generator (only its preset matters for --ground-truth).
struct TinyData {
  fs::path dir = fs::temp_directory_path() / ("hairgan_eval_recon_" + std::to_string(getpid()));
  std::string model;
  TinyData() {
    fs::remove_all(dir);
    fs::create_directories(dir / "data");
    const Bust bust = Bust::Procedural();
    DatasetManifest manifest;
    manifest.preset = "tiny";
    int k = 0;
    for (Family family : {Family::kBob, Family::kShoulderLength}) {
      Rng rng(5 + k);
      HairstyleParams params = RandomHairstyleParams(family, rng);
      params.strand_count = 800;
      params.points_per_strand = 30;
      PairOptions po;
      po.preset = "tiny";
      po.random_look = false;
      const TrainingPair pair =
          MakeTrainingPair(po, GenerateHairstyle(params, bust), bust, Pose{}, 3);
      SampleRecord r;
      r.id = "s" + std::to_string(k);
      r.hairstyle = FamilyName(family);
      r.split = "test";
      r.x_path = r.id + "_x.npy";
      r.y_path = r.id + "_y.npy";
      WriteSample((dir / "data").string(), r, pair.x, pair.y);
      manifest.samples.push_back(r);
      ++k;
    }
    WriteManifest((dir / "data").string(), manifest);
    model = (dir / "tiny.pt").string();
    net::SaveGenerator(model, net::Generator(GetPreset("tiny")));
  }
  ~TinyData() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

TEST(EvaluateReconstructions, GroundTruthVolumesOfTwoSamples) {
  const TinyData data;
  EvaluateReconstructionOptions options;
  options.model_path = data.model;
  options.data_dir = (data.dir / "data").string();
  options.ground_truth = true;
  options.reconstruct.synthesis.growth.strand_count = 1500;
  options.reconstruct.synthesis.growth.points_per_strand = 30;
  int seen = 0;
  const ReconstructionEvaluation e =
      EvaluateReconstructions(options, [&](const SampleReconstructionMetrics&) { ++seen; });
  ASSERT_EQ(e.samples.size(), 2u);
  EXPECT_EQ(seen, 2);
  std::printf(
      "tiny ground truth: silhouette IoU %.3f, volume IoU %.3f, holes %.0f/%.0f px "
      "(worst back %lld), standing %.3f\n",
      e.silhouette_iou, e.volume_iou, e.scalp_hole_front_px, e.scalp_hole_back_px,
      (long long)e.worst_scalp_hole_back_px, e.standing_share);
  // Y against itself.
  EXPECT_DOUBLE_EQ(e.volume_iou, 1.0);
  EXPECT_NEAR(e.silhouette_iou,
              (e.samples[0].reconstruction.image.silhouette_iou +
               e.samples[1].reconstruction.image.silhouette_iou) /
                  2,
              1e-12);
  EXPECT_GT(e.silhouette_iou, 0.5);
  int64_t worst = 0, standing = 0, upper = 0;
  for (const SampleReconstructionMetrics& s : e.samples) {
    worst = std::max(worst, s.reconstruction.scalp_holes_back.largest);
    standing += s.reconstruction.standing.standing;
    upper += s.reconstruction.standing.upper_head_strands;
  }
  EXPECT_EQ(e.worst_scalp_hole_back_px, worst);
  EXPECT_DOUBLE_EQ(e.standing_share, double(standing) / upper);
  // The tiny preset's 45 mm voxels grow sparse hair (measured: worst back hole 130 px of 128²,
  // 6.5 % standing); the cpu-preset bounds are in defects_test.cc and synth/crown_cover_test.cc.
  EXPECT_LE(e.worst_scalp_hole_back_px, 250);
  EXPECT_LT(e.standing_share, 0.12);

  // The JSON of --json: the samples in order and the means.
  const nlohmann::json j = EvaluationJson(options, e);
  EXPECT_EQ(j["volume"], "ground truth");
  EXPECT_EQ(j["split"], "test");
  EXPECT_EQ(j["model"], data.model);
  ASSERT_EQ(j["samples"].size(), 2u);
  EXPECT_EQ(j["samples"][1]["id"], e.samples[1].id);
  EXPECT_DOUBLE_EQ(j["samples"][1]["silhouette_iou"].get<double>(),
                   e.samples[1].reconstruction.image.silhouette_iou);
  EXPECT_EQ(j["samples"][0]["upper_head_strands"].get<int64_t>(),
            e.samples[0].reconstruction.standing.upper_head_strands);
  EXPECT_DOUBLE_EQ(j["mean"]["silhouette_iou"].get<double>(), e.silhouette_iou);
  EXPECT_DOUBLE_EQ(j["mean"]["volume_iou"].get<double>(), 1.0);
  EXPECT_EQ(j["mean"]["worst_scalp_hole_back_px"].get<int64_t>(), worst);
  EXPECT_DOUBLE_EQ(j["mean"]["standing_share"].get<double>(), e.standing_share);

  options.split = "val";
  EXPECT_THROW(EvaluateReconstructions(options), InvalidArgument);
  options.split = "nope";
  EXPECT_THROW(EvaluateReconstructions(options), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
