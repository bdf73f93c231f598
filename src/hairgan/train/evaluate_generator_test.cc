#include "hairgan/train/evaluate_generator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/net/model_file.h"

namespace hairgan::train {
namespace {

namespace fs = std::filesystem;

// A tiny-preset dataset of three test samples (a block of hair growing down, X showing it) and an
// untrained tiny generator.
struct TinyDataset {
  fs::path dir = fs::temp_directory_path() / ("hairgan_evaluate_" + std::to_string(getpid()));
  std::string model = (dir / "tiny.pt").string();
  TinyDataset() {
    fs::remove_all(dir);
    const Preset& p = GetPreset("tiny");
    DatasetManifest manifest;
    manifest.preset = "tiny";
    for (int k = 0; k < 3; ++k) {
      Maps x(4, p.image_size, p.image_size);
      Volume y(3, p.depth, p.height, p.width);
      for (int d = 3; d < 8; ++d)
        for (int h = 2 + k; h < 9 + k; ++h)
          for (int w = 4; w < 12; ++w) y.at(1, d, h, w) = -1;
      for (size_t i = 0; i < x.data.size() / 4; ++i) x.data[i] = 0.5f;
      SampleRecord r;
      r.id = "s" + std::to_string(k);
      r.hairstyle = r.id;
      r.split = k < 2 ? "test" : "train";
      r.x_path = r.id + ".x.npy";
      r.y_path = r.id + ".y.npy";
      WriteSample(dir.string(), r, x, y);
      manifest.samples.push_back(r);
    }
    WriteManifest(dir.string(), manifest);
    net::SaveGenerator(model, net::Generator(p));
  }
  ~TinyDataset() { fs::remove_all(dir); }
};

TEST(EvaluateGenerator, SamplesOfTheSplitTheirMeanAndTheJson) {
  const TinyDataset data;
  EvaluateGeneratorOptions o;
  o.model_path = data.model;
  o.data_dir = data.dir.string();
  std::vector<std::string> seen;
  const GeneratorEvaluation e =
      EvaluateGenerator(o, [&](const SampleVolumeMetrics& s) { seen.push_back(s.id); });
  ASSERT_EQ(e.samples.size(), 2u);  // the test split
  EXPECT_EQ(seen, (std::vector<std::string>{"s0", "s1"}));
  std::vector<VolumeMetrics> all;
  for (const SampleVolumeMetrics& s : e.samples) {
    EXPECT_GE(s.metrics.iou, 0.0);
    EXPECT_LE(s.metrics.iou, 1.0);
    all.push_back(s.metrics);
  }
  EXPECT_DOUBLE_EQ(e.mean.iou, AverageMetrics(all).iou);
  EXPECT_DOUBLE_EQ(e.mean.recall, AverageMetrics(all).recall);
  const nlohmann::json j = GeneratorEvaluationJson(o, e);
  EXPECT_EQ(j["samples"], 2);
  EXPECT_EQ(j["split"], "test");
  EXPECT_EQ(j["precision"], "float32");
  EXPECT_EQ(j["per_sample"][1]["sample"], "s1");
  EXPECT_DOUBLE_EQ(j["per_sample"][1]["iou"].get<double>(), e.samples[1].metrics.iou);
  EXPECT_DOUBLE_EQ(j["mean"]["precision"].get<double>(), e.mean.precision);
  // --limit spreads the samples; "all" takes every split.
  o.split = "all";
  o.limit = 2;
  const GeneratorEvaluation some = EvaluateGenerator(o);
  ASSERT_EQ(some.samples.size(), 2u);
  EXPECT_EQ(some.samples[1].id, "s1");  // EvenlySpacedIndices(3, 2) = {0, 1}
  o.limit = 0;
  EXPECT_EQ(EvaluateGenerator(o).samples.size(), 3u);
  o.split = "val";
  EXPECT_THROW(EvaluateGenerator(o), InvalidArgument);
  o.split = "nope";
  EXPECT_THROW(EvaluateGenerator(o), InvalidArgument);
  o.split = "test";
  o.limit = -1;
  EXPECT_THROW(EvaluateGenerator(o), InvalidArgument);
}

}  // namespace
}  // namespace hairgan::train
