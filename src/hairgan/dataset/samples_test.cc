#include "hairgan/dataset/samples.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

SampleRecord MakeRecord(const std::string& hairstyle, int pose, uint64_t seed) {
  SampleRecord r;
  r.hairstyle = hairstyle;
  r.pose = pose;
  r.id = hairstyle + "_m0_p" + std::to_string(pose);
  r.split = SplitOfHairstyle(hairstyle, seed, 0.1, 0.1);
  r.x_path = "samples/" + r.id + ".x.npy";
  r.y_path = "samples/" + r.id + ".y.npy";
  r.rotation_deg = {1.5, -20, 3};
  r.orient_iterations = 4;
  r.seed = 99 + pose;
  return r;
}

// An empty folder of this name under the system's temporary folder.
fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A tiny-preset manifest with seed 5 and no samples.
DatasetManifest TinyManifest(int poses_per_hairstyle) {
  DatasetManifest m;
  m.preset = "tiny";
  m.seed = 5;
  m.poses_per_hairstyle = poses_per_hairstyle;
  return m;
}

TEST(Samples, SplitIsByHairstyleAndNearTheFractions) {
  std::map<std::string, int> counts;
  for (int i = 0; i < 4000; ++i) counts[SplitOfHairstyle("h" + std::to_string(i), 7, 0.1, 0.1)]++;
  EXPECT_NEAR(counts["train"] / 4000.0, 0.8, 0.03);
  EXPECT_NEAR(counts["val"] / 4000.0, 0.1, 0.02);
  EXPECT_NEAR(counts["test"] / 4000.0, 0.1, 0.02);
  EXPECT_EQ(SplitOfHairstyle("h17", 7, 0.1, 0.1), SplitOfHairstyle("h17", 7, 0.1, 0.1));
}

TEST(Samples, WriteReadRoundTripWithQuantisation) {
  const fs::path dir = FreshDir("hairgan_samples_test");
  const SampleRecord r = MakeRecord("h0001", 3, 5);
  Maps x(4, 8, 8);
  for (size_t i = 0; i < x.data.size(); ++i) x.data[i] = (i % 17) / 16.0f;
  Volume y(3, 3, 4, 4);
  y.at(0, 1, 2, 3) = 0.6f;
  y.at(1, 1, 2, 3) = -0.8f;
  EXPECT_FALSE(SampleComplete(dir.string(), r, 8, 3, 4, 4));
  WriteSample(dir.string(), r, x, y);
  EXPECT_TRUE(SampleComplete(dir.string(), r, 8, 3, 4, 4));
  EXPECT_FALSE(SampleComplete(dir.string(), r, 16, 3, 4, 4));  // wrong preset
  const Maps xr = ReadSampleX(dir.string(), r);
  ASSERT_EQ(xr.data.size(), x.data.size());
  for (size_t i = 0; i < x.data.size(); ++i) EXPECT_NEAR(xr.data[i], x.data[i], 0.5f / 255 + 1e-6f);
  const Volume yr = ReadSampleY(dir.string(), r);
  EXPECT_NEAR(yr.at(0, 1, 2, 3), 0.6f, 0.5f / 127);
  EXPECT_NEAR(yr.at(1, 1, 2, 3), -0.8f, 0.5f / 127);
  EXPECT_EQ(yr.at(2, 0, 0, 0), 0.0f);
  // Plain NumPy semantics: dtype, shape, C order in the header.
  const NpyArray raw = ReadNpy((dir / r.y_path).string());
  EXPECT_EQ(raw.type, NpyType::kInt8);
  EXPECT_EQ(raw.shape, (std::vector<int64_t>{3, 3, 4, 4}));
  EXPECT_EQ(static_cast<int8_t>(raw.bytes[y.Index(0, 1, 2, 3)]), 76);  // round(0.6 · 127)
  fs::remove_all(dir);
}

TEST(Samples, ManifestRoundTripAndMerge) {
  const fs::path dir = FreshDir("hairgan_manifest_test");
  DatasetManifest a = TinyManifest(2);
  a.shard_count = 2;
  a.samples = {MakeRecord("h0001", 0, 5), MakeRecord("h0001", 1, 5)};
  WriteManifest(dir.string(), a);
  const DatasetManifest back = ReadManifest(dir.string());
  EXPECT_EQ(back.preset, "tiny");
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.samples[1].id, a.samples[1].id);
  EXPECT_EQ(back.samples[1].rotation_deg, a.samples[1].rotation_deg);
  EXPECT_EQ(back.samples[1].seed, a.samples[1].seed);
  DatasetManifest b = a;
  b.shard_index = 1;
  b.samples = {MakeRecord("h0002", 0, 5), MakeRecord("h0001", 1, 5)};
  const DatasetManifest merged = MergeManifests({b, a});
  ASSERT_EQ(merged.samples.size(), 3u);
  EXPECT_EQ(merged.samples[0].id, "h0001_m0_p0");
  EXPECT_EQ(merged.shard_count, 1);
  DatasetManifest c = a;
  c.preset = "cpu";
  EXPECT_THROW(MergeManifests({a, c}), InvalidArgument);
  b.samples[1].seed = 1;  // same id, different content
  EXPECT_THROW(MergeManifests({a, b}), InvalidArgument);
  // Corrupt manifests are refused with the file name.
  std::ofstream(dir / "manifest.json") << "{\"format\": \"hairgan-dataset\", \"preset\": \"tiny\"}";
  try {
    ReadManifest(dir.string());
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos);
  }
  fs::remove_all(dir);
}

// The orientation recipe travels with the manifest; an older manifest without it reads as the
// authors' recipe; shards must agree on it.
TEST(Samples, OrientRecipeRoundTripsDefaultsAndMustMatchToMerge) {
  const fs::path dir = FreshDir("hairgan_manifest_orient_test");
  DatasetManifest a = TinyManifest(1);
  a.orient.quadrature = true;
  a.orient.mask_fill_sigma = 4;
  a.orient.min_iterations = a.orient.max_iterations = 1;
  WriteManifest(dir.string(), a);
  const OrientRecipe back = ReadManifest(dir.string()).orient;
  EXPECT_TRUE(back.quadrature);
  EXPECT_EQ(back.mask_fill_sigma, 4.0);
  EXPECT_EQ(back.min_iterations, 1);
  EXPECT_EQ(back.max_iterations, 1);
  DatasetManifest b = a;
  b.orient = OrientRecipe();
  EXPECT_THROW(MergeManifests({a, b}), InvalidArgument);
  std::ofstream(dir / "manifest.json")
      << "{\"format\": \"hairgan-dataset\", \"preset\": \"tiny\", \"seed\": 1, "
         "\"poses_per_hairstyle\": 1, \"samples\": []}";
  const OrientRecipe old = ReadManifest(dir.string()).orient;
  EXPECT_FALSE(old.quadrature);
  EXPECT_EQ(old.mask_fill_sigma, 0.0);
  EXPECT_EQ(old.min_iterations, 3);
  EXPECT_EQ(old.max_iterations, 5);
  EXPECT_THROW(
      OrientRecipeFromJson(nlohmann::json{{"min_iterations", 4}, {"max_iterations", 2}}, "m.json"),
      FormatError);
  EXPECT_THROW(OrientRecipeFromJson(nlohmann::json{{"quadrature", "yes"}}, "m.json"), FormatError);
  fs::remove_all(dir);
}

}  // namespace
TEST(Samples, EvenlySpacedIndicesSpreadOverTheSplit) {
  EXPECT_EQ(EvenlySpacedIndices(10, 4), (std::vector<int64_t>{0, 2, 5, 7}));
  EXPECT_EQ(EvenlySpacedIndices(3, 8), (std::vector<int64_t>{0, 1, 2}));  // all when fewer
  EXPECT_TRUE(EvenlySpacedIndices(0, 5).empty());
  EXPECT_TRUE(EvenlySpacedIndices(5, 0).empty());
  // 48 of 720 validation samples (24 per hairstyle): 48 different hairstyles, not 2.
  const std::vector<int64_t> v = EvenlySpacedIndices(720, 48);
  ASSERT_EQ(v.size(), 48u);
  for (size_t i = 1; i < v.size(); ++i) EXPECT_EQ(v[i] - v[i - 1], 15);
}

}  // namespace hairgan
